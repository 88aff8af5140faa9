import type { GradingConfig } from '../grading/checkGradingConfig';

/** The most a scene that failed earns with graded scoring: never all its points. */
const MAX_FAILED_SHARE = 0.9;

/**
 * The share of its points a compared scene earns: 1 when it passed, else 0, or with `"scoring": "graded"` a share that
 * falls linearly from 1 at the limit `maxMeanError` to 0 at ten times it (at 10 levels for the default limit of 1),
 * and at most 0.9: a scene that failed never earns all its points, whatever limit it failed.
 */
export function sceneShare(
  passed: boolean,
  meanError: number,
  config: Pick<GradingConfig, 'scoring' | 'tolerances'>,
): number {
  if (passed) return 1;
  if (config.scoring !== 'graded') return 0;
  const limit = config.tolerances.maxMeanError > 0 ? config.tolerances.maxMeanError : 1;
  return Math.min(MAX_FAILED_SHARE, Math.max(0, (10 * limit - meanError) / (9 * limit)));
}
