import type { ShadingModel } from '../models/shadingModels';
import type { ChromiumSession } from './ChromiumSession';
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
  return finishSubmission(submission, models, seconds);
}

/**
 * Grades the class, `jobs` submissions at once (each on its own page of one browser), results in the folders' order.
 * A submission that runs past the time limit hangs the whole browser (its GPU process is shared): the browser is
 * restarted, and that submission and every other one in flight then are graded again afterwards, one at a time, where
 * running past the limit is a `TIME_LIMIT` error for that one alone. A page failing otherwise is `GRADING_FAILED`.
 */
export async function gradeClass(
  folders: readonly string[],
  jobs: number,
  session: ChromiumSession,
  context: GradingContext,
  done: (result: SubmissionResult) => void,
): Promise<SubmissionResult[]> {
  const results: SubmissionResult[] = new Array(folders.length);
  const suspects: number[] = [];
  const limit = context.config.timeLimit * 1000;
  const run = async (queue: number[], alone: boolean) => {
    let current = await session.newPage();
    for (let index = queue.shift(); index !== undefined; index = queue.shift()) {
      const submission = readSubmission(folders[index] as string, context.config, context.outputNames);
      if (current.generation !== session.generation) current = await session.newPage();
      const started = performance.now();
      const seconds = () => (performance.now() - started) / 1000;
      let result: SubmissionResult;
      try {
        result = await limited(gradeSubmission(current.page, submission, context), limit);
      } catch (error) {
        const hung = error instanceof TimeLimit;
        const spent = seconds();
        if (hung) await session.restart(current.generation);
        if (!alone && (hung || current.generation !== session.generation)) {
          suspects.push(index); // graded again alone: it hung the browser, or the browser went while it was drawn
          continue;
        }
        const message = hung
          ? `${submission.name} ran past the time limit of ${context.config.timeLimit} s (a shader that loops forever or runs too long); it is not graded`
          : `${submission.name} could not be graded: ${(error as Error).message.split('\n')[0]}`;
        result = failed(submission, context, { code: hung ? 'TIME_LIMIT' : 'GRADING_FAILED', message, log: '' }, spent);
        if (!hung) {
          await current.close();
          current = await session.newPage();
        }
      }
      results[index] = result;
      done(result);
    }
    await current.close();
  };
  const queue = folders.map((_, i) => i);
  const workers = Math.min(jobs, Math.max(1, folders.length));
  await Promise.all(Array.from({ length: workers }, () => run(queue, workers === 1)));
  if (suspects.length > 0)
    await run(
      suspects.sort((a, b) => a - b),
      true,
    );
  return results;
}
