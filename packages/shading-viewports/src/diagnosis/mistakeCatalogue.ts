import type { Mistake } from './Mistake';

/**
 * The assignment's usual mistakes, each one change to a correct flat, Gouraud, Phong or Blinn-Phong program. Changes
 * that draw the same picture in every scene are one entry named by their shared effect (the lines it lists are the
 * places to check); the diagnosis names an entry only where the picture tells it from every other.
 */
export const MISTAKE_CATALOGUE: readonly Mistake[] = [
  {
    id: 'light-in-world-space',
    description: 'the light position used in world space instead of eye space',
    choices: { lightSpace: 'world' },
  },
  {
    id: 'normals-by-model-view',
    description: 'normals brought to eye space by the model-view matrix instead of the normal matrix',
    models: ['gouraud', 'phong', 'blinn-phong'],
    choices: { normalMatrix: 'model-view' },
  },
  {
    id: 'not-renormalised',
    description: 'the interpolated normal is not re-normalised',
    models: ['phong', 'blinn-phong'],
    choices: { renormalize: false },
  },
  { id: 'no-guard', description: 'specular without the N·L > 0 guard', choices: { guard: false } },
  {
    // reflect(L, N) = −reflect(−L, N) and V = normalize(P) = −V flip R·V alike: one picture, so one entry by its effect.
    id: 'mirrored-highlight',
    description: 'the highlight is mirrored: the sign of R·V is flipped (check R = reflect(-L, N) and V = -P)',
    models: ['flat', 'gouraud', 'phong'],
    choices: { reflectSign: 1 },
  },
  {
    id: 'half-vector',
    description: 'the half vector in place of R·V',
    models: ['flat', 'gouraud', 'phong'],
    choices: { halfVector: true },
  },
  {
    id: 'per-vertex',
    description: 'the lighting per vertex in the Phong model',
    models: ['phong', 'blinn-phong'],
    choices: { perVertex: true },
  },
  { id: 'view-towards-light', description: 'V pointing towards the light', choices: { viewTowardsLight: true } },
  { id: 'no-clamp', description: 'no clamp: N·L without max(N·L, 0)', choices: { clamp: false } },
  { id: 'no-ambient', description: 'no ambient term', choices: { ambient: false } },
];
