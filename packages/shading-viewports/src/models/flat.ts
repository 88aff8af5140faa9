import { phongLighting } from '../core/lightingEquation';
import type { LightingSite } from './ReferenceShader';
import { defineModel } from './ShadingModelEntry';
import { vec3At } from './vectors';

/** Per fragment, on the triangle's own normal and the interpolated eye-space position. */
const lighting = {
  stage: 'fragment',
  equation: 'phong',
  inputs: (v, faceNormal) => ({ normal: faceNormal, positionEye: vec3At(v, 0) }),
} satisfies LightingSite;

/**
 * Flat shading: one normal per triangle. On the GPU the fragment stage takes
 * normalize(cross(dFdx(vPositionEye), dFdy(vPositionEye))): across one triangle the eye-space position is a linear
 * function of the pixel, so both derivatives lie in the triangle's plane and their cross product is its normal, on
 * the viewer's side. The reference gets that as `faceNormal`, computed once per triangle from its corners.
 */
export const flatModel = defineModel({
  name: 'flat',
  label: 'Flat',
  default: true,
  vertex: 'flat.vert.glsl',
  fragment: 'flat.frag.glsl',
  reference: {
    usesNormals: false,
    vertex: (positionEye) => [positionEye[0], positionEye[1], positionEye[2]],
    fragment: (v, faceNormal, u) => {
      const at = lighting.inputs(v, faceNormal);
      return phongLighting(at.normal, at.positionEye, u.lightEye, u.material, u.lightColor);
    },
    lighting,
  },
});
