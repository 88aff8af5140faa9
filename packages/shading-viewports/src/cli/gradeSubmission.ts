import { mkdirSync, writeFileSync } from 'node:fs';
import { join, posix } from 'node:path';
import { describeDifference } from '../grading/describeDifference';
import { diagnose } from '../grading/diagnose';
import type { ShadingModel } from '../models/shadingModels';
import { sceneVerdict } from '../grading/sceneVerdict';
import { encodePng } from './encodePng';
import type { GradingScene } from '../grading/configFields';
import { captureScene, mountSubmission } from './gradingPage';
import { finishSubmission } from './finishSubmission';
import type { GradingContext } from './GradingContext';
import type { ModelResult, SceneResult, SubmissionResult } from './gradingResults';
import type { SceneDiagnosis } from './SceneDiagnosis';
import type { PageOfCli } from './launchChromium';
import { sceneShare } from './sceneShare';
import { scenePoints } from './scenePoints';
import type { Submission } from './submissions';

/**
 * Grades one submission on `page`: mounts its programs once, draws every scene, compares each model's picture with the
 * reference, scores it, and for a failing scene names the catalogued mistake it clearly matches. Writes its PNGs.
 */
export async function gradeSubmission(
  page: PageOfCli,
  submission: Submission,
  context: GradingContext,
): Promise<SubmissionResult> {
  const { config, references, out } = context;
  const started = performance.now();
  const models: Record<string, ModelResult> = {};
  for (const model of Object.keys(config.models) as ShadingModel[]) {
    const error = submission.errors[model];
    const maxPoints = config.scenes.reduce((sum, _, i) => sum + scenePoints(config, i, model), 0);
    models[model] = { passed: !error, error: error ?? null, scenes: [], points: 0, maxPoints };
  }
  const graded = (Object.keys(submission.programs) as ShadingModel[]).filter((m) => !submission.errors[m]);
  if (graded.length > 0) {
    await mountSubmission(page, graded, submission.programs, context.meshOf(0, config.scenes[0] as GradingScene));
    for (const [i, scene] of config.scenes.entries()) {
      const capture = await captureScene(page, graded, scene, context.meshOf(i, scene));
      for (const model of graded) {
        const result = models[model] as ModelResult;
        const shot = capture[model];
        if (!shot) continue;
        const maxPoints = scenePoints(config, i, model);
        if ('error' in shot) {
          result.error ??= shot.error;
          result.passed = false;
          result.scenes.push({
            name: scene.name,
            meanError: null,
            offFraction: null,
            worstError: null,
            compared: 0,
            passed: false,
            failures: [shot.error.message.split('\n')[0] ?? ''],
            width: 0,
            height: 0,
            pictures: null,
            points: 0,
            maxPoints,
            hidden: scene.hidden,
            diagnosis: null,
          });
          continue;
        }
        const { pixels } = shot;
        const { frame, file } = references.correct(i, model, pixels.width, pixels.height);
        const comparison = sceneVerdict(model, scene.name, pixels, frame, config.tolerances);
        const base = posix.join('pictures', submission.outputName, `${model}-${i + 1}`);
        mkdirSync(join(out, 'pictures', submission.outputName), { recursive: true });
        writeFileSync(join(out, `${base}.png`), encodePng(pixels.width, pixels.height, pixels.data));
        writeFileSync(
          join(out, `${base}-difference.png`),
          encodePng(pixels.width, pixels.height, comparison.difference),
        );
        let diagnosis: SceneDiagnosis | null = null;
        if (!comparison.passed && comparison.judged) {
          const found = diagnose(pixels, references.sceneOptions(i), model, {
            catalogue: context.catalogue,
            render: references.renderer(i),
          });
          if (found) {
            const { mistake, mistakeMean, correctMean } = found;
            diagnosis = {
              mistake: mistake.id,
              description: mistake.description,
              mistakeMean,
              correctMean,
              picture: references.mistakeFile(i, model, mistake, found.frame),
            };
          } else {
            // No line proved: what differs, in words that name none.
            const effect = describeDifference(pixels, references.sceneOptions(i), model, {
              render: references.renderer(i),
            });
            if (effect) comparison.failures.push(effect);
          }
        }
        const points = maxPoints * sceneShare(comparison.passed, comparison.meanError, config);
        result.passed &&= comparison.passed;
        result.points += points;
        const sceneResult: SceneResult = {
          name: scene.name,
          meanError: comparison.meanError,
          offFraction: comparison.offFraction,
          worstError: comparison.worstError,
          compared: comparison.compared,
          passed: comparison.passed,
          failures: comparison.failures,
          width: pixels.width,
          height: pixels.height,
          pictures: { submission: `${base}.png`, reference: file, difference: `${base}-difference.png` },
          points,
          maxPoints,
          hidden: scene.hidden,
          diagnosis,
          ...(comparison.notJudged ? { notJudged: comparison.notJudged } : {}),
        };
        result.scenes.push(sceneResult);
      }
    }
  }
  return finishSubmission(submission, models, (performance.now() - started) / 1000);
}
