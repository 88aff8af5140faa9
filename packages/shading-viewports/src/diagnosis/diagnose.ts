import type { ShadingModel } from '../models/shadingModels';
import { renderReferenceFrame } from '../reference/renderReferenceFrame';
import type { ReferenceOptions } from '../reference/referenceTypes';
import { compareWithReference, type PixelsLike } from '../testing/compareWithReference';
import type { DiagnoseOptions } from './DiagnoseOptions';
import type { Diagnosis } from './Diagnosis';
import { MISTAKE_CATALOGUE } from './mistakeCatalogue';
import { mistakeOptions } from './mistakeOptions';

/** A mistake is named only when its picture is at most this share of the correct shading's distance… */
const CLEARLY = 0.5;
/** …and at least this many levels closer. */
const MARGIN = 1;

/**
 * Which catalogued mistake `picture` (a viewport's pixels, `width × height`) matches, when it matches it clearly
 * better than the correct shading of the same scene: the mistake's mean error at most half the correct one's and at
 * least 1 level below it. The closest such mistake wins (catalogue order breaks a tie); null when none is clearly
 * closer. `scene` is the reference renderer's options less model and size. Runs in Node and in a browser.
 */
export function diagnose(picture: PixelsLike, scene: Omit<ReferenceOptions, 'model' | 'width' | 'height'>, model: ShadingModel, options: DiagnoseOptions = {}): Diagnosis | null {
  const render = options.render ?? ((o: ReferenceOptions) => renderReferenceFrame(o));
  const sameTriangle = options.sameTriangle ?? model === 'flat';
  const base: ReferenceOptions = { ...scene, model, width: picture.width, height: picture.height };
  const distance = (frame: ReturnType<typeof renderReferenceFrame>) => compareWithReference(picture, frame, { sameTriangle }).meanError;
  const correctMean = distance(render(base, null));
  let best: Diagnosis | null = null;
  for (const mistake of options.catalogue ?? MISTAKE_CATALOGUE) {
    const variant = mistakeOptions(mistake, model);
    if (!variant) continue;
    const frame = render({ ...base, ...variant }, mistake);
    const mistakeMean = distance(frame);
    if (!best || mistakeMean < best.mistakeMean) best = { mistake, mistakeMean, correctMean, frame };
  }
  if (!best || best.mistakeMean > CLEARLY * correctMean || correctMean - best.mistakeMean < MARGIN) return null;
  return best;
}
