import { modelEntry, type ShadingModel } from '../models/shadingModels';
import { referenceInputs } from '../reference/referenceInputs';
import type { ReferenceFrame, ReferenceOptions } from '../reference/referenceTypes';
import type { Mistake } from './Mistake';
import { variantShader } from './variantShader';

/** The keys the frames of `partFrames` are drawn (and cached) under, as a `render`'s mistake. */
const NO_HIGHLIGHT: Mistake = {
  id: 'part-no-highlight',
  description: 'the correct shading less its highlight',
  choices: {},
};
const AMBIENT_ONLY: Mistake = { id: 'part-ambient-only', description: 'the ambient term alone', choices: {} };
const BROADER: Mistake = { id: 'part-broader-highlight', description: 'the exponent halved', choices: {} };
const NARROWER: Mistake = { id: 'part-narrower-highlight', description: 'the exponent doubled', choices: {} };
const FLIPPED: Mistake = { id: 'part-normal-flipped', description: 'the normal negated', choices: { normalSign: -1 } };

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

/**
 * The pictures a diagnosis tells a catalogued mistake from before naming it: `partFrames`' two, and the correct
 * shading with the exponent halved and doubled (a highlight broader or narrower than it should be, which an exponent, a
 * half vector or a wrong length all draw), and with the normal negated (the lit and the dark side swapped, which a
 * cross product in the wrong order or a negated matrix draw).
 */
export function effectFrames(
  base: ReferenceOptions,
  model: ShadingModel,
  render: (options: ReferenceOptions, mistake: Mistake | null) => ReferenceFrame,
): ReferenceFrame[] {
  const { noHighlight, ambientOnly } = partFrames(base, model, render);
  const material = referenceInputs(model, base).material;
  const exponent = (k: number) => ({ ...base, material: { ...material, shininess: material.shininess * k } });
  // The normal negated is a variant of a built-in model's program; a model of a course's own has no such variant.
  const flipped = modelEntry(model)
    ? [render({ ...base, shader: variantShader(model, FLIPPED.choices) }, FLIPPED)]
    : [];
  return [noHighlight, ambientOnly, render(exponent(0.5), BROADER), render(exponent(2), NARROWER), ...flipped];
}
