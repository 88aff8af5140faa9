import { blinnPhongLighting } from '../core/lightingEquation';
import { perFragmentInputs } from './perFragmentInputs';
import type { LightingSite } from './ReferenceShader';
import { defineModel } from './ShadingModelEntry';

/** Per fragment, on the same inputs as Phong (its vertex stage is Phong's). */
const lighting = { stage: 'fragment', equation: 'blinn-phong', inputs: perFragmentInputs } satisfies LightingSite;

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
      return blinnPhongLighting(at.normal, at.positionEye, u.lightEye, u.material, u.lightColor);
    },
    lighting,
  },
});
