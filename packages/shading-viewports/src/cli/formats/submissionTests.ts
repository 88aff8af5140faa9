import type { SceneResult, SubmissionResult } from '../gradingResults';
import type { SubmissionTest } from './SubmissionTest';

const round = (x: number) => Math.round(x * 1000) / 1000;

function sceneOutput(model: string, scene: SceneResult): string {
  if (scene.meanError === null) return scene.failures.join('\n');
  const numbers = `mean error ${scene.meanError.toFixed(3)} levels, ${(100 * (scene.offFraction ?? 0)).toFixed(2)} % of ${scene.compared} pixels off, worst ${scene.worstError}`;
  if (scene.passed) return `${model}, ${scene.name}: matches the reference (${numbers}).`;
  const lines = [`${model}, ${scene.name}: differs from the reference (${numbers}).`, ...scene.failures];
  const d = scene.diagnosis;
  if (d)
    lines.push(
      `Diagnosis: matches "${d.description}" at a mean of ${d.mistakeMean.toFixed(1)} levels; the correct shading is ${d.correctMean.toFixed(1)} levels away.`,
    );
  return lines.join('\n');
}

/**
 * The tests of one submission, in model then scene order: each scene of each model with its points, or, for a model
 * that could not be graded (a compile error, a time limit…), one erroring test per scene with the error's sentence.
 */
export function submissionTests(submission: SubmissionResult, scenes: readonly { name: string }[]): SubmissionTest[] {
  const tests: SubmissionTest[] = [];
  for (const [model, result] of Object.entries(submission.models)) {
    if (result.error && result.scenes.every((s) => s.meanError === null)) {
      const share = round(result.maxPoints / Math.max(1, scenes.length));
      const output = [`${model}: ${result.error.code}`, result.error.message, result.error.log]
        .filter(Boolean)
        .join('\n');
      for (const scene of scenes)
        tests.push({
          name: `${model}: ${scene.name}`,
          points: 0,
          maxPoints: share,
          status: 'error',
          output,
          hidden: false,
          pictures: [],
        });
      continue;
    }
    for (const scene of result.scenes) {
      const pictures: SubmissionTest['pictures'] = [];
      if (!scene.passed && scene.pictures) {
        pictures.push(
          { label: `${model}, ${scene.name}: your picture`, file: scene.pictures.submission },
          { label: `${model}, ${scene.name}: reference`, file: scene.pictures.reference },
          { label: `${model}, ${scene.name}: difference`, file: scene.pictures.difference },
        );
        if (scene.diagnosis)
          pictures.push({
            label: `${model}, ${scene.name}: ${scene.diagnosis.description}`,
            file: scene.diagnosis.picture,
          });
      }
      tests.push({
        name: `${model}: ${scene.name}`,
        points: round(scene.points),
        maxPoints: round(scene.maxPoints),
        status: scene.passed ? 'pass' : scene.meanError === null ? 'error' : 'fail',
        output: sceneOutput(model, scene),
        hidden: scene.hidden,
        pictures,
      });
    }
  }
  return tests;
}
