import type { SceneVerdict } from '../../grading';

/** `verdict`: a model's picture in a scene against the reference, in the grading CLI's numbers. */
export type LabVerdictEvent = Pick<
  SceneVerdict,
  'model' | 'scene' | 'meanError' | 'offFraction' | 'worstError' | 'passed' | 'compared'
>;

/** The `verdict` event of a verdict (what `onVerdict`, the element's event, `verdicts()` and lab.html's message carry). */
export function verdictEvent(verdict: SceneVerdict): LabVerdictEvent {
  const { model, scene, meanError, offFraction, worstError, passed, compared } = verdict;
  return { model, scene, meanError, offFraction, worstError, passed, compared };
}
