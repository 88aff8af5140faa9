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
    ? `${scene.mode === 'colors' ? 'the GPU’s blend against the reference’s: ' : ''}${run.stale ? 'the last good picture: ' : ''}mean error ${v.meanError.toFixed(3)} levels (at most ${tolerances.maxMeanError}) · ${pct(v.offFraction)} of ${v.compared} pixels more than ${tolerances.tolerance} levels off (at most ${pct(tolerances.maxOffFraction)}) · worst ${v.worstError}`
    : 'no verdict yet';
  const why = !v
    ? null
    : v.notJudged
      ? v.notJudged
      : v.passed
        ? null
        : [v.failures[0], run.difference].filter(Boolean).join('; ') || null;
  return { verdict, word, numbers, why };
}
