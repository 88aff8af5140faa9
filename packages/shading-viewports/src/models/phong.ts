import { phongLighting } from '../core/lightingEquation';
import type { LightingSite } from './ReferenceShader';
import { perFragmentInputs } from './perFragmentInputs';
import { defineModel } from './ShadingModelEntry';

/** Per fragment, on the interpolated normal made unit length again and the interpolated eye-space position. */
const lighting = { stage: 'fragment', equation: 'phong', inputs: perFragmentInputs } satisfies LightingSite;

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
    vertex: (positionEye, normalEye) => [
      positionEye[0],
      positionEye[1],
      positionEye[2],
      normalEye[0],
      normalEye[1],
      normalEye[2],
    ],
    fragment: (v, faceNormal, u) => {
      const at = lighting.inputs(v, faceNormal);
      return phongLighting(at.normal, at.positionEye, u.lightEye, u.material, u.lightColor);
    },
    lighting,
  },
});
