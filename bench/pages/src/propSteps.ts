// The prop change both pages make for the "redraw after a prop change" figure: the light's x, stepped through six
// values so that each step differs from the one before (and the first from the default, [3, 4, 5]).
import type { Triple } from '../../../packages/shading-viewports/src/props/propKinds';

/** The light position of prop-change step `step` (0, 1, 2, …); the same sequence on both pages, so pixels agree. */
export function lightPositionForStep(step: number): Triple {
  return [3.25 + 0.25 * (step % 6), 4, 5];
}
