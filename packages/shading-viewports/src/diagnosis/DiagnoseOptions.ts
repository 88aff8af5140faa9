import type { ReferenceFrame, ReferenceOptions } from '../reference/referenceTypes';
import type { Mistake } from './Mistake';

/** Options of `diagnose`. */
export interface DiagnoseOptions {
  /** The mistakes to try, default: `MISTAKE_CATALOGUE` (a course's own: `[...MISTAKE_CATALOGUE, ...mine]`). */
  catalogue?: readonly Mistake[];
  /** Leave out pixels next to another triangle, as the comparison does for flat shading, default: true for `'flat'`. */
  sameTriangle?: boolean;
  /** Draws a reference (the correct one, `mistake` null, or a mistake's), default: `renderReferenceFrame`; give one that caches frames across a class. */
  render?: (options: ReferenceOptions, mistake: Mistake | null) => ReferenceFrame;
}
