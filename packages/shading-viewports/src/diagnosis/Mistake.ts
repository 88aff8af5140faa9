import type { ShadingModel } from '../models/shadingModels';
import type { MistakeChoices } from './MistakeChoices';

/**
 * One catalogued mistake: a named change to the correct program, drawn by the reference renderer as a variant. A
 * course adds its own by writing more of these (see docs/grading.md, "The catalogue of mistakes").
 */
export interface Mistake {
  /** A short stable name for files and results: `'light-in-world-space'`. */
  id: string;
  /** What the student did, in words that finish "matches …": `'the light position used in world space instead of eye space'`. */
  description: string;
  /** The models a student can make it in, default: every model. */
  models?: readonly ShadingModel[];
  /** The change to the correct program. */
  choices: MistakeChoices;
}
