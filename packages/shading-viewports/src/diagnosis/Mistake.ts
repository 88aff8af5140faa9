import type { ShadingModel } from '../models/shadingModels';
import type { ModelReference } from '../models/ModelDefinition';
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
  /** The change to the correct program (of a built-in model). */
  choices: MistakeChoices;
  /**
   * A model of a course's own (docs/models.md): the variant reference that draws the mistake, in place of `choices`;
   * it is tried for the models `models` names only.
   */
  reference?: ModelReference<object>;
}
