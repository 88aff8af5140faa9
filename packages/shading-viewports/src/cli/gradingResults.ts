import type { ModelError } from './submissions';
import type { SceneDiagnosis } from './SceneDiagnosis';

/** One scene of one model of one submission, as results.json holds it. */
export interface SceneResult {
  name: string;
  meanError: number | null;
  offFraction: number | null;
  worstError: number | null;
  compared: number;
  passed: boolean;
  /** Why it failed, one sentence per limit (or the error the viewport showed). */
  failures: string[];
  /** The canvas's pixels (width × height). */
  width: number;
  height: number;
  /** The PNGs, relative to the folder of results.json. */
  pictures: { submission: string; reference: string; difference: string } | null;
  /** The points it earned, and could have earned. */
  points: number;
  maxPoints: number;
  /** Shown to students only after the due date. */
  hidden: boolean;
  /** For a failing scene, the catalogued mistake the picture clearly matches (with its picture), else null. */
  diagnosis: SceneDiagnosis | null;
  /** Present when the scene was not judged (too few pixels to compare: `passed` true, all its points): why, in a student's words. */
  notJudged?: string;
}

/** One scene of the config, as results.json lists it. */
export interface ResultScene {
  name: string;
  mesh: string;
  width: number;
  height: number;
  /** Shown to students only after the due date (absent in results.json of older versions: not hidden). */
  hidden?: boolean;
  /** The points it is worth in each model (absent in older results.json: each model's points shared equally). */
  points?: Record<string, number>;
}

/** One model of one submission. */
export interface ModelResult {
  passed: boolean;
  error: ModelError | null;
  scenes: SceneResult[];
  points: number;
  maxPoints: number;
}

/** One submission. */
export interface SubmissionResult {
  /** The submission's folder name, as handed in (any script). */
  name: string;
  /** The name its pictures and per-format files go under: unique in the class, the same on every run. */
  outputName: string;
  passed: boolean;
  /** Seconds this submission took to grade (all its models and scenes). */
  seconds: number;
  /** The points of every model and scene, earned and possible. */
  score: number;
  maxScore: number;
  models: Record<string, ModelResult>;
}

/** results.json. */
export interface GradingResults {
  passed: boolean;
  /** The scenes, in config order. */
  scenes: ResultScene[];
  /** `i/n` when this is one shard of a class, else null. */
  shard: string | null;
  submissions: SubmissionResult[];
}

function escapeXml(text: string): string {
  return text.replace(
    /[<>&"']/g,
    (c) => ({ '<': '&lt;', '>': '&gt;', '&': '&amp;', '"': '&quot;', "'": '&apos;' })[c] as string,
  );
}

/** junit.xml: one test case per submission and model (class = submission, name = model), failures and errors with their sentences. */
export function junitXml(results: GradingResults): string {
  const cases: string[] = [];
  let failures = 0;
  let errors = 0;
  for (const submission of results.submissions) {
    for (const [model, result] of Object.entries(submission.models)) {
      const open = `    <testcase classname="${escapeXml(submission.name)}" name="${escapeXml(model)}" time="${(submission.seconds / Math.max(1, Object.keys(submission.models).length)).toFixed(3)}"`;
      if (result.error) {
        errors++;
        cases.push(
          `${open}>\n      <error type="${escapeXml(result.error.code)}" message="${escapeXml(result.error.message.split('\n')[0] ?? '')}">${escapeXml([result.error.message, result.error.log].filter(Boolean).join('\n\n'))}</error>\n    </testcase>`,
        );
      } else if (!result.passed) {
        failures++;
        const lines = result.scenes
          .filter((s) => !s.passed)
          .map(
            (s) =>
              `${s.name}: ${s.failures.join('; ')}${s.diagnosis ? `; matches "${s.diagnosis.description}" at a mean of ${s.diagnosis.mistakeMean.toFixed(1)} levels (the correct shading: ${s.diagnosis.correctMean.toFixed(1)})` : ''}`,
          );
        cases.push(
          `${open}>\n      <failure type="REFERENCE_MISMATCH" message="${escapeXml(`${lines.length} of ${result.scenes.length} scenes differ from the reference`)}">${escapeXml(lines.join('\n'))}</failure>\n    </testcase>`,
        );
      } else {
        cases.push(`${open} />`);
      }
    }
  }
  const total = cases.length;
  return `<?xml version="1.0" encoding="UTF-8"?>\n<testsuites name="shading-viewports grade" tests="${total}" failures="${failures}" errors="${errors}">\n  <testsuite name="shading-viewports grade${results.shard ? ` (shard ${results.shard})` : ''}" tests="${total}" failures="${failures}" errors="${errors}">\n${cases.join('\n')}\n  </testsuite>\n</testsuites>\n`;
}

/** Whether a model passed its visible scenes: the verdict a printed line may show before the due date. */
const visiblyPassed = (r: ModelResult) => !r.error && r.scenes.every((scene) => scene.hidden || scene.passed);
const hasHidden = (s: SubmissionResult) => Object.values(s.models).some((r) => r.scenes.some((scene) => scene.hidden));

/**
 * The summary lines the CLI prints: each submission and model, then the totals and the time per submission (the run's
 * `seconds` over the submissions: what a class costs each one). The verdicts are over the visible scenes only (the
 * output a workflow's log shows a student); results.json, report.html and junit.xml have the hidden ones.
 */
export function summaryLines(results: GradingResults, seconds: number): string[] {
  const lines: string[] = [];
  for (const submission of results.submissions) {
    const parts = Object.entries(submission.models).map(
      ([model, r]) => `${model} ${r.error ? r.error.code : visiblyPassed(r) ? 'pass' : 'FAIL'}`,
    );
    const passed = Object.values(submission.models).every(visiblyPassed);
    lines.push(
      `${passed ? 'PASS' : 'FAIL'} ${submission.name}: ${parts.join(', ')}${hasHidden(submission) ? ' (visible scenes; the hidden ones are in results.json)' : ''}`,
    );
  }
  const hidden = results.submissions.some(hasHidden);
  const passed = results.submissions.filter((s) => Object.values(s.models).every(visiblyPassed)).length;
  const count = results.submissions.length;
  const models = Math.max(0, ...results.submissions.map((s) => Object.keys(s.models).length));
  lines.push(
    `${passed} of ${count} submissions passed${hidden ? ' the visible scenes' : ''}${results.shard ? ` (shard ${results.shard})` : ''}; ${seconds.toFixed(1)} s in all, ` +
      `${(count > 0 ? seconds / count : 0).toFixed(1)} s per submission (${models} models × ${results.scenes.length} scenes)`,
  );
  return lines;
}
