/**
 * The changes a catalogued mistake makes to a model's correct program, each one line of GLSL a student gets wrong.
 * Every field left out is the correct program's choice, so `{}` draws the correct shading.
 */
export interface MistakeChoices {
  /** `'world'`: the lighting takes the light's world-space position as if it were in eye space (no view matrix). */
  lightSpace?: 'eye' | 'world';
  /** `'model-view'`: normals brought to eye space by the upper 3 × 3 of the model-view matrix, not the normal matrix. */
  normalMatrix?: 'inverse-transpose' | 'model-view';
  /** `false`: the interpolated normal is used as it comes, not made unit length again (per-fragment models). */
  renormalize?: boolean;
  /** `false`: the specular term is added even where N·L ≤ 0. */
  guard?: boolean;
  /** `1`: R = reflect(L, N) in place of reflect(−L, N), which draws exactly what V = normalize(P) draws (R·V flipped), default: −1. */
  reflectSign?: 1 | -1;
  /** `true`: the highlight from (N·H)^shininess with H = normalize(L + V), in place of (R·V)^shininess. */
  halfVector?: boolean;
  /** `true`: a per-fragment model lit per vertex, its colours interpolated (Gouraud's stage). */
  perVertex?: boolean;
  /** `true`: V = normalize(lightEye − positionEye), the direction to the light, in place of the direction to the eye. */
  viewTowardsLight?: boolean;
  /** `false`: the diffuse term N·L without max(N·L, 0), and the vertex colour not clamped to [0, 1]. */
  clamp?: boolean;
  /** `-1`: the normal negated (N = −normalize(…)): the lit and the dark side swap, default: 1. */
  normalSign?: 1 | -1;
  /** `false`: no ambient term. */
  ambient?: boolean;
}
