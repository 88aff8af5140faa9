// The fields of one scene of a grading config: its name, mesh and size, the props of the component that draw it
// (checked by the component's own validation), its points and whether it is hidden.
import { SHADING_MODELS, isShadingModel, type ShadingModel } from '../models/shadingModels';
import { PRIMITIVE_NAMES, isPrimitiveName } from '../mesh/primitives/primitives';
import { describe, isRecord } from '../props/describe';
import { specOf, type PropName } from '../props/propTable';
import { SCENE_PROP_NAMES, type ScenePropName } from '../props/sceneProps';
import { numberCheck, problem, type ConfigProblem, type Field, type JsonSchema } from './schema';

/** The JSON Schema of points per model: `{ "phong": 10 }`. */
export const POINTS_SCHEMA: JsonSchema = {
  type: 'object',
  properties: Object.fromEntries(SHADING_MODELS.map((model) => [model, { type: 'number', minimum: 0 }])),
  // A model of the course's own, by its name in the config's "models".
  additionalProperties: { type: 'number', minimum: 0 },
};

/** Points per model, each a number of 0 or more. */
export function checkPoints(
  input: unknown,
  where: string,
  problems: ConfigProblem[],
): Partial<Record<ShadingModel, number>> | undefined {
  if (input === undefined) return undefined;
  if (!isRecord(input))
    return problem(problems, where, ` must be points per model such as { "phong": 10 }, got ${describe(input)}`);
  const points: Partial<Record<ShadingModel, number>> = {};
  const before = problems.length;
  for (const [model, value] of Object.entries(input)) {
    if (!isShadingModel(model)) {
      problem(problems, where, `: unknown shading model ${describe(model)}; use ${SHADING_MODELS.join(', ')}`);
      continue;
    }
    const checked = numberCheck('a number of 0 or more', false)(value, `${where}.${model}`, problems);
    if (checked !== undefined) points[model] = checked;
  }
  return problems.length === before ? points : undefined;
}

/** A scene prop's field: any value the component's own validation takes, kept as written. */
function sceneProp(name: PropName): Field<unknown> {
  return {
    description: `As the component's \`${name}\` prop (docs/props.md); default: the prop's default.`,
    json: {},
    check(input, where, problems) {
      if (input === undefined) return undefined;
      const errors: string[] = [];
      specOf(name).resolve(input, errors);
      const scene = where.slice(0, -(name.length + 1));
      for (const error of errors) problems.push({ kind: 'config', name: where, message: `${scene}: ${error}` });
      return errors.length === 0 ? input : undefined;
    },
  };
}

const positiveSize = numberCheck('a positive number of CSS pixels', true);

/** The fields of a scene, in the order its keys are listed. */
export const SCENE_FIELDS = {
  name: {
    description:
      'The scene\'s name in results.json and the reports, unique in the config; default: "scene 1", "scene 2", …',
    json: { type: 'string' },
    check: (input, where, problems) =>
      input === undefined || input === '' || typeof input === 'string'
        ? (input as string | undefined) || undefined
        : problem(problems, where, ` must be a string, got ${describe(input)}`),
  } satisfies Field<string>,
  mesh: {
    description: `A built-in mesh (${PRIMITIVE_NAMES.join(', ')}) or a mesh file relative to the config.`,
    json: { type: 'string', minLength: 1, examples: [...PRIMITIVE_NAMES] },
    required: true,
    check: (input, where, problems, context) =>
      typeof input === 'string' && input !== ''
        ? isPrimitiveName(input)
          ? input
          : context.resolvePath(input)
        : problem(
            problems,
            where,
            ` must be a built-in mesh (${PRIMITIVE_NAMES.join(', ')}) or a file relative to the config, got ${describe(input)}`,
          ),
  } satisfies Field<string>,
  width: {
    description: 'CSS pixels of each viewport across (may be fractional).',
    json: { type: 'number', exclusiveMinimum: 0 },
    required: true,
    check: (input, where, problems) =>
      input === undefined
        ? problem(problems, where, ' must be a positive number of CSS pixels, got undefined')
        : positiveSize(input, where, problems),
  } satisfies Field<number>,
  height: {
    description: 'CSS pixels of each viewport down (may be fractional).',
    json: { type: 'number', exclusiveMinimum: 0 },
    required: true,
    check: (input, where, problems) =>
      input === undefined
        ? problem(problems, where, ' must be a positive number of CSS pixels, got undefined')
        : positiveSize(input, where, problems),
  } satisfies Field<number>,
  ...(Object.fromEntries(SCENE_PROP_NAMES.map((name) => [name, sceneProp(name)])) as Record<
    ScenePropName,
    Field<unknown>
  >),
  points: {
    description: "This scene's points in every model, or per model; default: a share of the model's points.",
    json: { anyOf: [{ type: 'number', minimum: 0 }, POINTS_SCHEMA] },
    check: (input, where, problems) =>
      typeof input === 'number' && input >= 0 ? input : checkPoints(input, where, problems),
  } satisfies Field<number | Partial<Record<ShadingModel, number>>>,
  hidden: {
    description:
      'Graded, but its result shown to students only after the due date (where the system can); default: false.',
    json: { type: 'boolean' },
    check: (input, where, problems) =>
      input === undefined || typeof input === 'boolean'
        ? input
        : problem(problems, where, ` must be true or false, got ${describe(input)}`),
  } satisfies Field<boolean>,
};
