import type { ShadingModel } from '../models/shadingModels';
import { referenceInputs } from '../reference/referenceInputs';
import type { ReferenceFrame, ReferenceOptions } from '../reference/referenceTypes';
import type { Mistake } from './Mistake';

/** The keys the frames of `partFrames` are drawn (and cached) under, as a `render`'s mistake. */
const NO_HIGHLIGHT: Mistake = {
  id: 'part-no-highlight',
  description: 'the correct shading less its highlight',
  choices: {},
};
const AMBIENT_ONLY: Mistake = { id: 'part-ambient-only', description: 'the ambient term alone', choices: {} };

/**
 * The correct shading of a scene less its highlight, and its ambient term alone: the pictures of effects that many
 * different lines of code draw (a highlight that vanishes, a light that does not reach), which the diagnosis tells a
 * catalogued mistake from before naming it, and where `describeDifference` finds the highlight and the dark side.
 */
export function partFrames(
  base: ReferenceOptions,
  model: ShadingModel,
  render: (options: ReferenceOptions, mistake: Mistake | null) => ReferenceFrame,
): { noHighlight: ReferenceFrame; ambientOnly: ReferenceFrame } {
  const material = referenceInputs(model, base).material;
  const black = [0, 0, 0] as const;
  return {
    noHighlight: render({ ...base, material: { ...material, specular: black } }, NO_HIGHLIGHT),
    ambientOnly: render({ ...base, material: { ...material, diffuse: black, specular: black } }, AMBIENT_ONLY),
  };
}
