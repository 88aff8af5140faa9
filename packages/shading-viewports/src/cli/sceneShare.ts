import type { GradingConfig } from '../grading/checkGradingConfig';

/**
 * The share of its points a compared scene earns: 1 when it passed, else 0, or with `"scoring": "graded"` a share that
 * falls linearly from 1 at the limit `maxMeanError` to 0 at ten times it (at 10 levels for the default limit of 1).
 */
export function sceneShare(
  passed: boolean,
  meanError: number,
  config: Pick<GradingConfig, 'scoring' | 'tolerances'>,
): number {
  if (passed) return 1;
  if (config.scoring !== 'graded') return 0;
  const limit = config.tolerances.maxMeanError > 0 ? config.tolerances.maxMeanError : 1;
  return Math.min(1, Math.max(0, (10 * limit - meanError) / (9 * limit)));
}
