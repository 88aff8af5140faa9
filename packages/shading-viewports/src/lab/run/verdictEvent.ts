import type { SceneVerdict } from '../../grading';

/**
 * `verdict`: a model's picture in a scene against the reference, in the grading CLI's numbers. A scene with too few
 * pixels to judge has `judged` false and `passed` true (it costs no points in the CLI either).
 */
export type LabVerdictEvent = Pick<
  SceneVerdict,
  'model' | 'scene' | 'meanError' | 'offFraction' | 'worstError' | 'passed' | 'compared' | 'judged'
>;

/** The `verdict` event of a verdict (what `onVerdict`, the element's event, `verdicts()` and lab.html's message carry). */
export function verdictEvent(verdict: SceneVerdict): LabVerdictEvent {
  const { model, scene, meanError, offFraction, worstError, passed, compared, judged } = verdict;
  return { model, scene, meanError, offFraction, worstError, passed, compared, judged };
}
