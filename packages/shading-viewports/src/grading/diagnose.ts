import type { ShadingModel } from '../models/shadingModels';
import { renderReferenceFrame } from '../reference/renderReferenceFrame';
import type { ReferenceOptions } from '../reference/referenceTypes';
import type { DiagnoseOptions } from '../diagnosis/DiagnoseOptions';
import type { Diagnosis } from '../diagnosis/Diagnosis';
import { MISTAKE_CATALOGUE } from '../diagnosis/mistakeCatalogue';
import { mistakeOptions } from '../diagnosis/mistakeOptions';
import { compareWithReference, type PixelsLike } from './compareWithReference';
import { sameTriangleFor } from './tolerances';

/** A mistake is named only when its picture is at most this share of the correct shading's distance… */
const CLEARLY = 0.5;
/** …and at least this many levels closer than the correct shading and than every other mistake… */
const MARGIN = 1;
/** …and within this many levels of the picture (a far picture that happens to be nearer one mistake matches none). */
const MATCH = 3;

/**
 * Which catalogued mistake `picture` (a viewport's pixels, `width × height`) matches, when it matches it clearly
 * better than the correct shading of the same scene and than every other mistake: its mean error at most half the
 * correct one's, at least 1 level below it and below the next closest mistake's, and at most 3 levels. Null when none is clearly closer
 * (two mistakes that draw nearly the same picture in this scene name neither). `scene` is the reference renderer's
 * options less model and size. Runs in Node and in a browser.
 */
export function diagnose(
  picture: PixelsLike,
  scene: Omit<ReferenceOptions, 'model' | 'width' | 'height'>,
  model: ShadingModel,
  options: DiagnoseOptions = {},
): Diagnosis | null {
  const render = options.render ?? ((o: ReferenceOptions) => renderReferenceFrame(o));
  const sameTriangle = options.sameTriangle ?? sameTriangleFor(model);
  const base: ReferenceOptions = { ...scene, model, width: picture.width, height: picture.height };
  const distance = (frame: ReturnType<typeof renderReferenceFrame>) =>
    compareWithReference(picture, frame, { sameTriangle }).meanError;
  const correctMean = distance(render(base, null));
  const found: Diagnosis[] = [];
  for (const mistake of options.catalogue ?? MISTAKE_CATALOGUE) {
    const variant = mistakeOptions(mistake, model);
    if (!variant) continue;
    const frame = render({ ...base, ...variant }, mistake);
    found.push({ mistake, mistakeMean: distance(frame), correctMean, frame });
  }
  const [best, next] = found.sort((a, b) => a.mistakeMean - b.mistakeMean);
  if (
    !best ||
    best.mistakeMean > MATCH ||
    best.mistakeMean > CLEARLY * correctMean ||
    correctMean - best.mistakeMean < MARGIN
  )
    return null;
  if (next && next.mistakeMean - best.mistakeMean < MARGIN) return null;
  return best;
}
