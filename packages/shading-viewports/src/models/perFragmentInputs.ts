import type { LightingSite } from './ReferenceShader';
import { normalize, vec3At } from './vectors';

/**
 * The lighting inputs of the per-fragment models (Phong, Blinn-Phong), from their varyings (position at 0, normal at
 * 3): the interpolated normal made unit length again (a blend of unit vectors is shorter than 1) and the position.
 */
export const perFragmentInputs: Extract<LightingSite, { stage: 'fragment' }>['inputs'] = (v) => ({
  normal: normalize(vec3At(v, 3)),
  positionEye: vec3At(v, 0),
});
