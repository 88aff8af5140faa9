import type { ReferenceFrame } from '../reference/referenceTypes';
import type { Mistake } from './Mistake';

/** What `diagnose` found: the catalogued mistake a picture matches, both distances in 8-bit levels, and its picture. */
export interface Diagnosis {
  mistake: Mistake;
  /** The mean error between the picture and the mistake's reference (as `compareWithReference` measures it). */
  mistakeMean: number;
  /** The mean error between the picture and the correct reference. */
  correctMean: number;
  /** The mistake as the reference renderer draws it, at the picture's size. */
  frame: ReferenceFrame;
}
