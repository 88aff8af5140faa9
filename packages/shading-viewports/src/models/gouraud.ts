import { phongLighting } from '../core/lightingEquation';
import { defineModel } from './ShadingModelEntry';
import { normalize, vec3At } from './vectors';

/** Gouraud shading: the lighting equation at each corner; the rasteriser blends the three colours. */
export const gouraudModel = defineModel({
  name: 'gouraud',
  label: 'Gouraud',
  default: true,
  vertex: 'gouraud.vert.glsl',
  fragment: 'gouraud.frag.glsl',
  reference: {
    usesNormals: true,
    vertex: (positionEye, normalEye, u) => [...phongLighting(normalize(normalEye), positionEye, u.lightEye, u.material, u.lightColor)],
    fragment: (v) => vec3At(v, 0),
  },
});
