import { phongLighting } from '../core/lightingEquation';
import type { LightingSite } from './ReferenceShader';
import { defineModel } from './ShadingModelEntry';
import { normalize, vec3At } from './vectors';

/** Per vertex, on the vertex's normal made unit length and its eye-space position. */
const lighting = {
  stage: 'vertex',
  equation: 'phong',
  inputs: (positionEye, normalEye) => ({ normal: normalize(normalEye), positionEye }),
} satisfies LightingSite;

/** Gouraud shading: the lighting equation at each corner; the rasteriser blends the three colours. */
export const gouraudModel = defineModel({
  name: 'gouraud',
  label: 'Gouraud',
  default: true,
  vertex: 'gouraud.vert.glsl',
  fragment: 'gouraud.frag.glsl',
  reference: {
    usesNormals: true,
    vertex: (positionEye, normalEye, u) => {
      const at = lighting.inputs(positionEye, normalEye);
      return [...phongLighting(at.normal, at.positionEye, u.lightEye, u.material, u.lightColor)];
    },
    fragment: (v) => vec3At(v, 0),
    lighting,
  },
});
