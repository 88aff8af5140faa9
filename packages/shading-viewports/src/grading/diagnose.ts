import type { ShadingModel } from '../models/shadingModels';
import { renderReferenceFrame } from '../reference/renderReferenceFrame';
import type { ReferenceFrame, ReferenceOptions } from '../reference/referenceTypes';
import { clearMatch } from '../diagnosis/clearMatch';
import type { DiagnoseOptions } from '../diagnosis/DiagnoseOptions';
import type { Diagnosis } from '../diagnosis/Diagnosis';
import type { Mistake } from '../diagnosis/Mistake';
import { MISTAKE_CATALOGUE } from '../diagnosis/mistakeCatalogue';
import { mistakeOptions } from '../diagnosis/mistakeOptions';
import { effectFrames } from '../diagnosis/partFrames';
import type { PixelsLike } from './compareWithReference';
import { referenceMask } from './referenceMask';
import { sameTriangleFor } from './tolerances';

/**
 * Which catalogued mistake `picture` (a viewport's pixels, `width × height`) matches, when its picture proves it: the
 * picture is within 2 levels of that mistake's picture (mean, and at most 3 % of its pixels more than 4 off), and
 * clearly closer to it than to the correct shading and to every other entry's picture over the channels where the two
 * differ and the mistake's picture is not clipped (see `clearMatch`), and than the pictures of effects that many lines
 * draw (the correct shading less its highlight, the ambient term alone, the exponent halved or doubled). Null when none is proved: two entries that
 * draw nearly the same picture in this scene, an entry that draws only such an effect here, a picture far from all of
 * them, or one whose difference lies only where pictures clip (`describeDifference` then says what differs). `scene`
 * is the reference renderer's options less model and size. Runs in Node and in a browser.
 */
export function diagnose(
  picture: PixelsLike,
  scene: Omit<ReferenceOptions, 'model' | 'width' | 'height'>,
  model: ShadingModel,
  options: DiagnoseOptions = {},
): Diagnosis | null {
  const render = options.render ?? ((o: ReferenceOptions) => renderReferenceFrame(o));
  const base: ReferenceOptions = { ...scene, model, width: picture.width, height: picture.height };
  const correct = render(base, null);
  const tried: { mistake: Mistake; frame: ReferenceFrame }[] = [];
  for (const mistake of options.catalogue ?? MISTAKE_CATALOGUE) {
    const variant = mistakeOptions(mistake, model, scene.uniforms?.[model]);
    if (variant) tried.push({ mistake, frame: render({ ...base, ...variant }, mistake) });
  }
  const mask = referenceMask(correct, { sameTriangle: options.sameTriangle ?? sameTriangleFor(model) });
  // The effects many lines draw are candidates too, never named: a mistake that only loses the highlight, or only
  // changes its size, is not proved.
  const effects = effectFrames(base, model, render);
  const candidates = [correct, ...tried.map((t) => t.frame), ...effects].map((frame) => frame.pixels);
  const { index, means } = clearMatch(picture, candidates, mask);
  const found = tried[index - 1];
  if (index < 1 || !found) return null;
  return { ...found, mistakeMean: means[index] as number, correctMean: means[0] as number };
}
