import { phongLighting } from '../core/lightingEquation';
import { defineModel } from './ShadingModelEntry';
import { normalize, vec3At } from './vectors';

/**
 * Phong shading: position and normal are blended, and the normal made unit length again per pixel (a blend of unit
 * vectors is shorter than 1), then the equation runs for every pixel.
 */
export const phongModel = defineModel({
  name: 'phong',
  label: 'Phong',
  default: true,
  vertex: 'phong.vert.glsl',
  fragment: 'phong.frag.glsl',
  reference: {
    usesNormals: true,
    vertex: (positionEye, normalEye) => [positionEye[0], positionEye[1], positionEye[2], normalEye[0], normalEye[1], normalEye[2]],
    fragment: (v, _faceNormal, u) => phongLighting(normalize(vec3At(v, 3)), vec3At(v, 0), u.lightEye, u.material, u.lightColor),
  },
});
