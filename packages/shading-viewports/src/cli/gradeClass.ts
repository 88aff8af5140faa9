import type { ShadingModel } from '../models/shadingModels';
import type { ChromiumSession } from './ChromiumSession';
import { finishSubmission } from './finishSubmission';
import { GraderFault } from './GraderFault';
import { drawBudget, TimeLimit } from './drawBudget';
import type { PageOfCli } from './launchChromium';
import { gradeSubmission } from './gradeSubmission';
import type { GradingContext } from './GradingContext';
import type { ModelResult, SubmissionResult } from './gradingResults';
import type { ModelError } from './ModelError';
import { scenePoints } from './scenePoints';
import { readSubmission, type Submission } from './submissions';

/** A page that crashed, or whose browser went, while a submission was drawn. */
const crashed = (error: unknown) => /crash|closed/i.test((error as Error).message ?? '');

/** `submission` graded on `page` within a budget of `ms` of the browser's work (`drawBudget`). */
function limited(page: PageOfCli, submission: Submission, context: GradingContext, ms: number) {
  return gradeSubmission(drawBudget(page, ms).page, submission, context);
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
 * `submission` graded again one model at a time, each on a fresh page and in its own time budget, after the whole of
 * it hung or crashed the browser: a model that runs past the limit alone, or crashes the page while it alone is drawn,
 * is `TIME_LIMIT` naming its files (its program is what the page was running); the other models are graded as usual,
 * in a restarted browser. A page that cannot even be opened is no model's fault: that stays a grader fault
 * (`PAGE_CRASHED`, `PAGE_UNRESPONSIVE`, from `session.newPage`).
 */
async function gradeModelByModel(
  submission: Submission,
  session: ChromiumSession,
  context: GradingContext,
  limit: number,
  spent: number,
): Promise<SubmissionResult> {
  const { config } = context;
  const started = performance.now();
  const models: Record<string, ModelResult> = {};
  for (const [model, files] of Object.entries(config.models) as [
    ShadingModel,
    { vertex: string; fragment: string },
  ][]) {
    const maxPoints = config.scenes.reduce((sum, _, i) => sum + scenePoints(config, i, model), 0);
    const program = submission.programs[model];
    const own = submission.errors[model];
    if (own || !program) {
      models[model] = { passed: !own, error: own ?? null, scenes: [], points: 0, maxPoints };
      continue;
    }
    const page = await session.newPage();
    try {
      const alone: Submission = { ...submission, programs: { [model]: program }, errors: {} };
      const result = await limited(page.page, alone, context, limit);
      models[model] = result.models[model] as ModelResult;
      await page.close();
    } catch (error) {
      if (error instanceof GraderFault) throw error;
      const hung = error instanceof TimeLimit;
      const down = !hung && crashed(error);
      // A hung browser is killed; a crashed page may have taken the browser with it: a fresh one either way.
      if (hung || down) await session.restart(page.generation);
      else await page.close();
      const where = `${model} (${files.vertex}, ${files.fragment})`;
      const why = (error as Error).message?.split('\n')[0] ?? String(error);
      const message = hung
        ? `${where} ran past the time limit of ${config.timeLimit} s alone (a shader that loops forever or runs too long); it is not graded, the other models are`
        : down
          ? `${where} crashed the browser's page while it alone was drawn (${why}); it is not graded, the other models are`
          : `${where} could not be graded: ${why}`;
      models[model] = {
        passed: false,
        error: { code: hung || down ? 'TIME_LIMIT' : 'GRADING_FAILED', message, log: '' },
        scenes: [],
        points: 0,
        maxPoints,
      };
    }
  }
  return finishSubmission(submission, models, spent + (performance.now() - started) / 1000);
}

/**
 * Grades the class, `jobs` submissions at once (each on its own page of one browser), results in the folders' order.
 * A submission that runs past the time limit hangs the whole browser (its GPU process is shared): the browser is
 * restarted, and that submission and every other one in flight then are graded again afterwards, one at a time (so is
 * one that crashes its page), where
 * a submission that runs past the limit (or crashes its page) alone is graded again model by model, each in its own time
 * budget (`gradeModelByModel`), so that one looping shader costs only its own model. A page failing otherwise is
 * `GRADING_FAILED`.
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
        result = await limited(current.page, submission, context, limit);
      } catch (error) {
        const hung = error instanceof TimeLimit;
        const spent = seconds();
        if (hung) await session.restart(current.generation);
        if (!alone && (hung || crashed(error) || current.generation !== session.generation)) {
          // Graded again alone: it hung the browser, crashed its page, or the browser went while it was drawn.
          suspects.push(index);
          if (!hung && current.generation === session.generation) {
            await current.close();
            current = await session.newPage();
          }
          continue;
        }
        if (hung || crashed(error)) {
          if (!hung) await current.close();
          result = await gradeModelByModel(submission, session, context, limit, spent);
          current = await session.newPage();
        } else {
          const message = `${submission.name} could not be graded: ${(error as Error).message.split('\n')[0]}`;
          result = failed(submission, context, { code: 'GRADING_FAILED', message, log: '' }, spent);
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
