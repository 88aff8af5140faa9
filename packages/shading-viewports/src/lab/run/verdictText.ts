import type { Tolerances } from '../../grading';
import type { ActiveScene } from '../scene/labScene';
import type { ModelRun } from './ModelRun';

/** What a model's verdict line says, as data for its markup. */
export interface VerdictText {
  /** `data-lab-verdict`: the verdict on the last good picture (`not-judged` where the scene has too few pixels to judge). */
  verdict: 'pass' | 'fail' | 'not-judged' | 'none';
  /** The word shown: pass, fail, not judged here, does not compile, drawing…, or why there is no verdict. */
  word: string;
  /** The numbers, in the grading CLI's measures, or "no verdict yet". */
  numbers: string;
  /**
   * For a failure, the first limit missed, then what differs (`describeDifference`, the CLI's sentence) once known;
   * for a scene not judged, why (`notJudged`, in the student's words); else null.
   */
  why: string | null;
}

const pct = (fraction: number) => `${(100 * fraction).toFixed(2)} %`;

/**
 * The first limit a failing verdict missed, named without its number (the numbers stand before it: a verdict is one
 * line that says each thing once).
 */
function firstMissed(v: NonNullable<ModelRun['verdict']>, tolerances: Tolerances): string | undefined {
  if (v.meanError > tolerances.maxMeanError) return `missed: mean error above ${tolerances.maxMeanError}`;
  if (v.offFraction > tolerances.maxOffFraction) return `missed: more than ${pct(tolerances.maxOffFraction)} off`;
  return v.failures[0];
}

/** A model's verdict line from its run: the same verdict, numbers and sentences the grading CLI gives that picture. */
export function verdictText(run: ModelRun, scene: ActiveScene, tolerances: Tolerances): VerdictText {
  const v = run.verdict;
  const verdict = !v ? 'none' : !v.judged ? 'not-judged' : v.passed ? 'pass' : 'fail';
  const word =
    run.status === 'unavailable'
      ? 'no WebGL here: your shaders cannot run'
      : scene.mode === 'colors'
        ? 'vertex colours: nothing of yours is drawn, no verdict'
        : run.status === 'error'
          ? 'does not compile'
          : verdict === 'none'
            ? 'drawing…'
            : verdict === 'not-judged'
              ? 'not judged here'
              : verdict;
  const numbers = v
    ? `${scene.mode === 'colors' ? 'the GPU’s blend against the reference’s: ' : ''}${run.stale ? 'the last good picture: ' : ''}mean error ${v.meanError.toFixed(3)} levels · ${pct(v.offFraction)} of ${v.compared} pixels more than ${tolerances.tolerance} levels off · worst ${v.worstError}`
    : 'no verdict yet';
  const why = !v
    ? null
    : v.notJudged
      ? v.notJudged
      : v.passed
        ? null
        : [firstMissed(v, tolerances), run.difference].filter(Boolean).join('; ') || null;
  return { verdict, word, numbers, why };
}
