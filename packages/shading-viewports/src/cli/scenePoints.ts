import type { ShadingModel } from '../models/shadingModels';
import type { GradingConfig } from '../grading/checkGradingConfig';

/**
 * The points scene `index` is worth in `model`: its own `points` (a number for every model, or this model's), else an
 * equal share of what the model's `points` leave after the scenes that give their own; 1 when the model has none.
 */
export function scenePoints(
  config: Pick<GradingConfig, 'points' | 'scenes'>,
  index: number,
  model: ShadingModel,
): number {
  const own = (i: number) => {
    const points = config.scenes[i]?.points;
    return typeof points === 'number' ? points : points?.[model];
  };
  const mine = own(index);
  if (mine !== undefined) return mine;
  const total = config.points[model];
  if (total === undefined) return 1;
  const given = config.scenes.map((_, i) => own(i));
  const left = total - given.reduce<number>((sum, p) => sum + (p ?? 0), 0);
  return Math.max(0, left) / given.filter((p) => p === undefined).length;
}
