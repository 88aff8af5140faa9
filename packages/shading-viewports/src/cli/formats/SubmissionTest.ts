/** One test as every system shows it: a model in a scene, its points rounded so that a submission's add up. */
export interface SubmissionTest {
  name: string;
  model: string;
  /** The scene's index in the config. */
  scene: number;
  /** Earned and possible, in hundredths: the possible ones sum to the config's total (`largestRemainder`). */
  points: number;
  maxPoints: number;
  /** `error`: the model could not be graded (it earns nothing); `fail`: drawn and different from the reference. */
  status: 'pass' | 'fail' | 'error';
  /** What failed, the numbers and the diagnosis, in sentences. */
  output: string;
  hidden: boolean;
  /** The scene's pictures (paths in the results folder), failing scenes only. */
  pictures: { label: string; file: string }[];
}
