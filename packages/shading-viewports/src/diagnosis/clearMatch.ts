// The rule that decides whether a picture proves one candidate (the correct shading or a catalogued mistake) against
// all the others: evidence counts only where the candidates differ and where the named one is not clipped.

/** A channel value counts as evidence for a candidate only between these (0 and 255 are where pictures clip). */
const UNCLIPPED_LOW = 1;
const UNCLIPPED_HIGH = 254;
/** Two candidates differ at a channel when their values are more than this many levels apart. */
const DIFFERS = 6;
/** The picture's mean error against the named candidate, over the mask, at most this many levels… */
const MATCH = 2;
/** …with at most this share of its pixels more than `OFF_LEVELS` off (room for a GPU's rounding, not for another effect)… */
const OFF_SHARE = 0.03;
const OFF_LEVELS = 4;
/** …and against each rival, over the channels where the two differ, at most this share of its error against the rival… */
const CLEARLY = 0.25;
/** …over at least this many such channel values (and this share of the compared pixels), else the two are not told apart. */
const MIN_EVIDENCE = 24;
const MIN_EVIDENCE_SHARE = 0.004;

/** What `clearMatch` measured of the named candidate, or why none is named. */
export interface ClearMatch {
  /** The index of the candidate the picture proves, or -1. */
  index: number;
  /** The picture's mean error against each candidate over the mask (the largest of the channels' means, in levels). */
  means: number[];
}

function meanError(picture: ArrayLike<number>, frame: ArrayLike<number>, mask: ArrayLike<number>): [number, number] {
  const sums = [0, 0, 0];
  let compared = 0;
  let off = 0;
  for (let p = 0; p < mask.length; p++) {
    if (!mask[p]) continue;
    compared++;
    let worst = 0;
    for (let c = 0; c < 3; c++) {
      const error = Math.abs((picture[4 * p + c] as number) - (frame[4 * p + c] as number));
      sums[c]! += error;
      worst = Math.max(worst, error);
    }
    if (worst > OFF_LEVELS) off++;
  }
  return [Math.max(...sums) / Math.max(1, compared), off / Math.max(1, compared)];
}

/** True when `picture` is clearly closer to `named` than to `rival` where the two differ and `named` is unclipped. */
function provesAgainst(
  picture: ArrayLike<number>,
  named: ArrayLike<number>,
  rival: ArrayLike<number>,
  mask: ArrayLike<number>,
  compared: number,
): boolean {
  let evidence = 0;
  let toNamed = 0;
  let toRival = 0;
  for (let p = 0; p < mask.length; p++) {
    if (!mask[p]) continue;
    for (let c = 0; c < 3; c++) {
      const n = named[4 * p + c] as number;
      const r = rival[4 * p + c] as number;
      if (Math.abs(n - r) <= DIFFERS || n < UNCLIPPED_LOW || n > UNCLIPPED_HIGH) continue;
      const value = picture[4 * p + c] as number;
      evidence++;
      toNamed += Math.abs(value - n);
      toRival += Math.abs(value - r);
    }
  }
  return evidence >= Math.max(MIN_EVIDENCE, MIN_EVIDENCE_SHARE * compared) && toNamed <= CLEARLY * toRival;
}

/**
 * Which of `candidates` (pictures of the same scene, RGBA like `picture`) the picture proves: the closest one (ties to
 * the earlier), when the picture matches it over `mask` (mean error ≤ 2 levels, ≤ 3 % of pixels more than 4 off) and,
 * against every other candidate, the channels where the two differ by more than 6 levels and the closest is not
 * clipped at 0 or 255 are enough (24, and 0.4 % of the compared pixels) and the picture's error there is at most a
 * quarter of its error against the other. A picture where everything clips (all white) proves nothing: any candidate
 * that clips there matches it. -1 when none is proved.
 */
export function clearMatch(
  picture: { data: ArrayLike<number> },
  candidates: readonly ArrayLike<number>[],
  mask: ArrayLike<number>,
): ClearMatch {
  const measured = candidates.map((frame) => meanError(picture.data, frame, mask));
  const means = measured.map(([mean]) => mean);
  let index = -1;
  for (let i = 0; i < means.length; i++) if (index < 0 || (means[i] as number) < (means[index] as number)) index = i;
  if (index < 0) return { index, means };
  const [mean, off] = measured[index] as [number, number];
  let compared = 0;
  for (let p = 0; p < mask.length; p++) if (mask[p]) compared++;
  const named = candidates[index] as ArrayLike<number>;
  const proved =
    mean <= MATCH &&
    off <= OFF_SHARE &&
    candidates.every((rival, i) => i === index || provesAgainst(picture.data, named, rival, mask, compared));
  return { index: proved ? index : -1, means };
}
