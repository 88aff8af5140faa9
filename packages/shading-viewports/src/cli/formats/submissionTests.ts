import type { ModelResult, ResultScene, SceneResult, SubmissionResult } from '../gradingResults';

/** What the tests need of a scene of results.json: its name, whether it is hidden, its points per model. */
export type TestScene = Pick<ResultScene, 'name' | 'hidden' | 'points'>;
import { hundredths, largestRemainder } from './largestRemainder';
import type { SubmissionTest } from './SubmissionTest';

function sceneOutput(model: string, scene: SceneResult): string {
  if (scene.meanError === null) return scene.failures.join('\n');
  const numbers = `mean error ${scene.meanError.toFixed(3)} levels, ${(100 * (scene.offFraction ?? 0)).toFixed(2)} % of ${scene.compared} pixels off, worst ${scene.worstError}`;
  if (scene.notJudged) return `${model}, ${scene.name}: ${scene.notJudged}`;
  if (scene.passed) return `${model}, ${scene.name}: matches the reference (${numbers}).`;
  const lines = [`${model}, ${scene.name}: differs from the reference (${numbers}).`, ...scene.failures];
  const d = scene.diagnosis;
  if (d)
    lines.push(
      `Diagnosis: matches "${d.description}" at a mean of ${d.mistakeMean.toFixed(1)} levels; the correct shading is ${d.correctMean.toFixed(1)} levels away.`,
    );
  return lines.join('\n');
}

function pictures(model: string, scene: SceneResult | undefined): SubmissionTest['pictures'] {
  if (!scene || scene.passed || !scene.pictures) return [];
  const list = [
    { label: `${model}, ${scene.name}: your picture`, file: scene.pictures.submission },
    { label: `${model}, ${scene.name}: reference`, file: scene.pictures.reference },
    { label: `${model}, ${scene.name}: difference`, file: scene.pictures.difference },
  ];
  if (scene.diagnosis)
    list.push({ label: `${model}, ${scene.name}: ${scene.diagnosis.description}`, file: scene.diagnosis.picture });
  return list;
}

/** The points scene `i` is worth in `model`: the config's (results.scenes), else the result's, else an equal share. */
function worth(model: string, result: ModelResult, scenes: readonly TestScene[], i: number): number {
  return scenes[i]?.points?.[model] ?? result.scenes[i]?.maxPoints ?? result.maxPoints / Math.max(1, scenes.length);
}

/**
 * The tests of one submission, in model then scene order, one for each scene of each model: its status, output and
 * points. A model that could not be graded (a compile error, a time limit, an empty source…) is an erroring test in
 * every scene, with the error's sentence and no points. The possible points are rounded to hundredths by largest
 * remainder, so that they sum to the config's total exactly; a passed test earns its rounded points, one that did not
 * pass at most its rounded points less 0.01 (graded scoring), never all of them.
 */
export function submissionTests(submission: SubmissionResult, scenes: readonly TestScene[]): SubmissionTest[] {
  const raw: (SubmissionTest & { exact: number; earned: number })[] = [];
  for (const [model, result] of Object.entries(submission.models)) {
    const error = result.error
      ? [`${model}: ${result.error.code}`, result.error.message, result.error.log].filter(Boolean).join('\n')
      : null;
    for (const [i, config] of scenes.entries()) {
      const scene = result.scenes[i];
      const status = error || !scene || scene.meanError === null ? 'error' : scene.passed ? 'pass' : 'fail';
      raw.push({
        name: `${model}: ${config.name}`,
        model,
        scene: i,
        points: 0,
        maxPoints: 0,
        status,
        output: error ?? (scene ? sceneOutput(model, scene) : `${model}, ${config.name}: not drawn`),
        hidden: config.hidden ?? scene?.hidden ?? false,
        pictures: error ? [] : pictures(model, scene),
        exact: worth(model, result, scenes, i),
        earned: status === 'error' ? 0 : (scene?.points ?? 0),
      });
    }
  }
  // By largest remainder twice: each model's points in hundredths so that they sum to the total, then each model's
  // scenes so that they sum to the model's.
  const byModel = Object.keys(submission.models).map((model) => raw.filter((t) => t.model === model));
  const modelTotals = largestRemainder(
    byModel.map((tests) => tests.reduce((sum, t) => sum + t.exact, 0)),
    raw.reduce((sum, t) => sum + t.exact, 0),
  );
  const rounded = byModel.flatMap((tests, k) =>
    largestRemainder(
      tests.map((t) => t.exact),
      modelTotals[k] as number,
    ),
  );
  return raw.map(({ exact: _exact, earned, ...test }, i) => {
    const maxPoints = rounded[i] as number;
    const points =
      test.status === 'pass' ? maxPoints : Math.max(0, Math.min(hundredths(earned), hundredths(maxPoints - 0.01)));
    return { ...test, maxPoints, points };
  });
}

/** A submission's score and maximum as every format writes them: the sums of its tests' rounded points. */
export function testTotals(tests: readonly SubmissionTest[]): { score: number; maxScore: number } {
  return {
    score: hundredths(tests.reduce((sum, t) => sum + t.points, 0)),
    maxScore: hundredths(tests.reduce((sum, t) => sum + t.maxPoints, 0)),
  };
}
