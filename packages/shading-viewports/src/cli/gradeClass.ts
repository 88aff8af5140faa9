import type { ShadingModel } from '../models/shadingModels';
import type { ChromiumSession } from './chromiumSession';
import { finishSubmission } from './finishSubmission';
import { gradeSubmission } from './gradeSubmission';
import type { GradingContext } from './GradingContext';
import type { ModelResult, SubmissionResult } from './gradingResults';
import type { ModelError } from './ModelError';
import { scenePoints } from './scenePoints';
import { readSubmission, type Submission } from './submissions';

class TimeLimit extends Error {}

/** `promise`, or a TimeLimit after `ms`. */
function limited<T>(promise: Promise<T>, ms: number): Promise<T> {
  let timer: NodeJS.Timeout | undefined;
  const limit = new Promise<never>((_, fail) => (timer = setTimeout(() => fail(new TimeLimit()), ms)));
  return Promise.race([promise, limit]).finally(() => clearTimeout(timer));
}

/** Every model of a submission with `error` (those already failed keep their own), none of its points earned. */
function failed(submission: Submission, context: GradingContext, error: ModelError, seconds: number): SubmissionResult {
  const { config } = context;
  const models: Record<string, ModelResult> = {};
  for (const model of Object.keys(config.models) as ShadingModel[]) {
    const maxPoints = config.scenes.reduce((sum, _, i) => sum + scenePoints(config, i, model), 0);
    models[model] = { passed: false, error: submission.errors[model] ?? error, scenes: [], points: 0, maxPoints };
  }
  return finishSubmission(submission.name, models, seconds);
}

/**
 * Grades the class, `jobs` submissions at once (each on its own page of one browser), results in the folders' order.
 * A submission that runs past the time limit is a `TIME_LIMIT` error and the browser is restarted; a submission whose
 * page went with a restart it did not cause is graded again; one whose page fails otherwise is a `GRADING_FAILED` error.
 */
export async function gradeClass(folders: readonly string[], jobs: number, session: ChromiumSession, context: GradingContext, done: (result: SubmissionResult) => void): Promise<SubmissionResult[]> {
  const results: SubmissionResult[] = new Array(folders.length);
  let next = 0;
  const limit = context.config.timeLimit * 1000;
  const worker = async () => {
    let current = await session.newPage();
    while (next < folders.length) {
      const index = next++;
      const submission = readSubmission(folders[index] as string, context.config);
      let result: SubmissionResult | null = null;
      for (let attempt = 0; result === null; attempt++) {
        if (current.generation !== session.generation) current = await session.newPage();
        const started = performance.now();
        const seconds = () => (performance.now() - started) / 1000;
        try {
          result = await limited(gradeSubmission(current.page, submission, context), limit);
        } catch (error) {
          if (error instanceof TimeLimit) {
            const message = `${submission.name} ran past the time limit of ${context.config.timeLimit} s (a shader that loops forever or runs too long); it is not graded`;
            result = failed(submission, context, { code: 'TIME_LIMIT', message, log: '' }, seconds());
            await session.restart(current.generation);
          } else if (current.generation !== session.generation && attempt === 0) {
            continue; // its page went with another submission's restart: grade it again on a new one
          } else {
            result = failed(submission, context, { code: 'GRADING_FAILED', message: `${submission.name} could not be graded: ${(error as Error).message.split('\n')[0]}`, log: '' }, seconds());
            await current.close();
            current = await session.newPage();
          }
        }
      }
      results[index] = result;
      done(result);
    }
    await current.close();
  };
  await Promise.all(Array.from({ length: Math.min(jobs, Math.max(1, folders.length)) }, worker));
  return results;
}
