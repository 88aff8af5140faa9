import { blinnPhongLighting } from '../core/lightingEquation';
import { defineModel } from './ShadingModelEntry';
import { normalize, vec3At } from './vectors';

/**
 * Blinn-Phong shading: Phong shading (per fragment, the same vertex stage) with the half vector H = normalize(L + V)
 * and (N·H)^shininess in place of (R·V)^shininess. Not one of the default viewports: it is the lesson beside Phong.
 */
export const blinnPhongModel = defineModel({
  name: 'blinn-phong',
  label: 'Blinn-Phong',
  default: false,
  vertex: 'phong.vert.glsl',
  fragment: 'blinn-phong.frag.glsl',
  reference: {
    usesNormals: true,
    vertex: (positionEye, normalEye) => [positionEye[0], positionEye[1], positionEye[2], normalEye[0], normalEye[1], normalEye[2]],
    fragment: (v, _faceNormal, u) => blinnPhongLighting(normalize(vec3At(v, 3)), vec3At(v, 0), u.lightEye, u.material, u.lightColor),
  },
});
