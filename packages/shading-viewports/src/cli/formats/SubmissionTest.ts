/** One test as every system shows it: a model in a scene, or a model that could not be graded. */
export interface SubmissionTest {
  name: string;
  points: number;
  maxPoints: number;
  status: 'pass' | 'fail' | 'error';
  /** What failed, the numbers and the diagnosis, in sentences. */
  output: string;
  hidden: boolean;
  /** The scene's pictures (paths in the results folder), failing scenes only. */
  pictures: { label: string; file: string }[];
}
