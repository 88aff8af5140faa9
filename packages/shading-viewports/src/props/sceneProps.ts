// The scene: the props that change the picture, read from the prop table (each entry marked with `scenePart`). The
// grading config's scene keys and check, the reference's inputs, the CLI's grading page and the lab's scene and its
// cache key all take their list from here, so a new prop that changes the picture is one entry of the table.
import { PROP_NAMES, specOf, type PROP_TABLE, type PropName } from './propTable';

/** The names of the props whose table entry marks them as changing the picture. */
export type ScenePropName = {
  [K in PropName]: (typeof PROP_TABLE)[K] extends { scene: object } ? K : never;
}[PropName];

/** The props of a scene as given (each checked by its own entry where it is read). */
export type SceneInputs = { [K in ScenePropName]?: unknown };

/** The table's props that change the picture, in table order. */
export const SCENE_PROP_NAMES: readonly ScenePropName[] = PROP_NAMES.filter(
  (name) => specOf(name).scene !== undefined,
) as ScenePropName[];

/** The scene props that `values` sets (those not undefined), in table order; nothing else of it. */
export function sceneInputsOf(values: object): SceneInputs {
  const inputs: Record<string, unknown> = {};
  for (const name of SCENE_PROP_NAMES) {
    const value = (values as Record<string, unknown>)[name];
    if (value !== undefined) inputs[name] = value;
  }
  return inputs as SceneInputs;
}
