import type { ModelResult, SubmissionResult } from './gradingResults';
import type { Submission } from './submissions';

/** A submission's result from its models' (a model with an error earns nothing). */
export function finishSubmission(
  { name, outputName }: Pick<Submission, 'name' | 'outputName'>,
  models: Record<string, ModelResult>,
  seconds: number,
): SubmissionResult {
  for (const model of Object.values(models)) if (model.error) model.points = 0;
  const all = Object.values(models);
  return {
    name,
    outputName,
    passed: all.every((m) => m.passed),
    seconds,
    score: all.reduce((sum, m) => sum + m.points, 0),
    maxScore: all.reduce((sum, m) => sum + m.maxPoints, 0),
    models,
  };
}
