/** The limits of a verdict: a grading config's `tolerances`, and the options of `compareWithReference`. */
export interface Tolerances {
  /** A pixel is "off" when some channel differs by more than this many 8-bit levels, default: 2. */
  tolerance: number;
  /** A pass needs the mean error at most this, in levels, default: 1. */
  maxMeanError: number;
  /** A pass needs at most this fraction of the compared pixels off, default: 0.005 (0.5 %). */
  maxOffFraction: number;
  /** A pass needs at least this fraction of all pixels compared (a mask that keeps nothing proves nothing), default: 0.04. */
  minComparedFraction: number;
}

/** The limits of the package's own GPU-against-reference suite: those of a config without `tolerances`. */
export const DEFAULT_TOLERANCES: Readonly<Tolerances> = {
  tolerance: 2,
  maxMeanError: 1,
  maxOffFraction: 0.005,
  minComparedFraction: 0.04,
};

/** Whether a model's verdict leaves out pixels next to another triangle: flat shading, whose faces each have a colour. */
export function sameTriangleFor(model: string): boolean {
  return model === 'flat';
}
