import type { Mistake } from '../diagnosis/Mistake';
import type { GradingConfig } from '../grading/checkGradingConfig';
import type { GradingScene } from '../grading/configFields';
import type { ReferenceCache } from './ReferenceCache';

/** What grading one submission needs besides the submission: the class's config, references, mistakes and folder. */
export interface GradingContext {
  config: GradingConfig;
  references: ReferenceCache;
  catalogue: readonly Mistake[];
  /** The URL (or built-in name) the page loads scene `i`'s mesh from. */
  meshOf: (i: number, scene: GradingScene) => string;
  out: string;
  /** The class's output names (`outputNames`), by submission name. */
  outputNames?: ReadonlyMap<string, string>;
}
