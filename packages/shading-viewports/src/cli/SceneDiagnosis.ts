/** A catalogued mistake a failing scene's picture matches (see src/diagnosis/). */
export interface SceneDiagnosis {
  mistake: string;
  description: string;
  /** Mean error from the mistake's picture, and from the correct one, in 8-bit levels. */
  mistakeMean: number;
  correctMean: number;
  /** The mistake's picture, relative to the folder of results.json. */
  picture: string;
}
