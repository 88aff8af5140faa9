import type { ReferenceFrame } from '../reference/referenceTypes';
import { notJudgedReason } from './notJudgedReason';
import { referenceMask } from './referenceMask';
import { DEFAULT_TOLERANCES, type Tolerances } from './tolerances';

/** An RGBA picture, 8 bits a channel, the top row first (a `readViewportPixels` result, a reference frame's pixels…). */
export interface PixelsLike {
  width: number;
  height: number;
  data: ArrayLike<number>;
}

/** Options of `compareWithReference`: the mask, and the limits (each default: `DEFAULT_TOLERANCES`, those of the package's own GPU-against-reference suite: 2 levels, a mean of 1, 0.5 % off, 4 % compared). */
export interface CompareOptions extends Partial<Tolerances> {
  /** 1 where a pixel is compared, `width * height` entries, default: `referenceMask(reference, { sameTriangle })` for a reference frame, every pixel otherwise. */
  mask?: ArrayLike<number>;
  /** With the default mask, also leave out pixels next to another triangle (use it for flat shading), default: false. */
  sameTriangle?: boolean;
}

/** How far a picture is from the reference, over the compared pixels. */
export interface ReferenceComparison {
  /** Pixels compared. */
  compared: number;
  /** The largest of the three per-channel mean absolute errors, in 8-bit levels. */
  meanError: number;
  /** Fraction of the compared pixels with some channel more than `tolerance` levels off. */
  offFraction: number;
  /** The largest error of any channel of any compared pixel, in levels. */
  worstError: number;
  /** True when judged and within every limit of the options. */
  passed: boolean;
  /** Why `passed` is false, one sentence per failed limit (empty when it passed, and when it was not judged). */
  failures: string[];
  /** False when the mask keeps fewer than `minComparedFraction` of the pixels: too few to tell a right picture from a wrong one. */
  judged: boolean;
  /** Why it was not judged, in a student's words (`notJudgedReason`); null when judged. */
  notJudged: string | null;
}

function isFrame(reference: PixelsLike | ReferenceFrame): reference is ReferenceFrame {
  return 'triangle' in reference && 'pixels' in reference;
}

/**
 * Compares a picture (e.g. a student shader's viewport, from `readViewportPixels`) with the reference renderer's
 * frame of the same scene (`renderReferenceFrame` from `shading-viewports/reference`), pixel for pixel where the mask
 * is set, with the statistics and limits the package's own suite uses: mean absolute error per channel ≤ 1 level and
 * at most 0.5 % of pixels more than 2 levels off. Red, green and blue are compared; alpha is not. A mask that keeps
 * fewer than `minComparedFraction` (4 %) of the pixels is not judged: `judged` false, `passed` false, and `notJudged`
 * says why (the numbers are still given).
 */
export function compareWithReference(
  pixels: PixelsLike,
  reference: PixelsLike | ReferenceFrame,
  options: CompareOptions = {},
): ReferenceComparison {
  const expected = isFrame(reference) ? reference.pixels : reference.data;
  const { width, height } = reference;
  if (pixels.width !== width || pixels.height !== height) {
    throw new Error(
      `compareWithReference: the picture is ${pixels.width} x ${pixels.height} but the reference is ${width} x ${height}; render the reference at the canvas size`,
    );
  }
  const mask =
    options.mask ??
    (isFrame(reference) ? referenceMask(reference, { sameTriangle: options.sameTriangle ?? false }) : null);
  if (mask && mask.length !== width * height)
    throw new Error(
      `compareWithReference: the mask has ${mask.length} entries, not width * height = ${width * height}`,
    );
  const tolerance = options.tolerance ?? DEFAULT_TOLERANCES.tolerance;
  const sums = [0, 0, 0];
  let compared = 0;
  let off = 0;
  let worstError = 0;
  for (let p = 0; p < width * height; p++) {
    if (mask && !mask[p]) continue;
    compared++;
    let worst = 0;
    for (let c = 0; c < 3; c++) {
      const error = Math.abs((pixels.data[4 * p + c] as number) - (expected[4 * p + c] as number));
      sums[c]! += error;
      worst = Math.max(worst, error);
    }
    if (worst > tolerance) off++;
    worstError = Math.max(worstError, worst);
  }
  const meanError = Math.max(...sums) / Math.max(1, compared);
  const offFraction = off / Math.max(1, compared);
  const maxMeanError = options.maxMeanError ?? DEFAULT_TOLERANCES.maxMeanError;
  const maxOffFraction = options.maxOffFraction ?? DEFAULT_TOLERANCES.maxOffFraction;
  const minCompared = (options.minComparedFraction ?? DEFAULT_TOLERANCES.minComparedFraction) * width * height;
  const judged = compared >= minCompared;
  const notJudged = judged
    ? null
    : notJudgedReason({ compared, needed: Math.ceil(minCompared), width, height }, options.sameTriangle ?? false);
  const failures: string[] = [];
  if (meanError > maxMeanError) failures.push(`mean error ${meanError.toFixed(3)} levels is above ${maxMeanError}`);
  if (offFraction > maxOffFraction)
    failures.push(
      `${(100 * offFraction).toFixed(2)} % of pixels are more than ${tolerance} levels off (at most ${(100 * maxOffFraction).toFixed(2)} % allowed)`,
    );
  if (!judged) return { compared, meanError, offFraction, worstError, passed: false, failures: [], judged, notJudged };
  return { compared, meanError, offFraction, worstError, passed: failures.length === 0, failures, judged, notJudged };
}
