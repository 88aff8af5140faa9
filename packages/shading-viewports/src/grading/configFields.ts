// The fields of a grading config, top level: what each key holds, its JSON Schema and its check.
import { SHADING_MODELS, isBuiltInModel, isShadingModel, type ShadingModel } from '../models/shadingModels';
import { describe, isRecord } from '../props/describe';
import type { ShaderBindings } from '../props/bindingVocabulary';
import { checkBindings } from './checkBindings';
import { POINTS_SCHEMA, SCENE_FIELDS, checkPoints } from './sceneFields';
import { nestedObject, numberCheck, objectSchema, problem, type Field, type ValuesOf } from './schema';
import type { Tolerances } from './tolerances';

/** Where a model's two files are, in each submission folder; for a model of the course's own, its module too. */
export interface ModelFiles {
  vertex: string;
  fragment: string;
  /** A model of the course's own: the JS module whose default export is the model, resolved (a path or a URL). */
  module?: string;
  /** The lab's starting programs of a model of the course's own, resolved; default: none. */
  starters?: { vertex: string; fragment: string };
}

/** One scene as the config's check gives it: its name (given or "scene N") and `hidden` always set. */
export type GradingScene = Omit<ValuesOf<typeof SCENE_FIELDS>, 'name' | 'hidden'> & { name: string; hidden: boolean };

const limit = (description: string): Field<number> => ({
  description,
  json: { type: 'number', minimum: 0 },
  check: numberCheck('a number of 0 or more', false),
});

/** The fields of `tolerances`. */
const TOLERANCE_FIELDS = {
  tolerance: limit('A pixel is "off" when some channel differs by more than this many 8-bit levels; default: 2.'),
  maxMeanError: limit('A pass needs the mean error at most this, in levels; default: 1.'),
  maxOffFraction: limit('A pass needs at most this fraction of the compared pixels off; default: 0.005.'),
  minComparedFraction: limit('A pass needs at least this fraction of all pixels compared; default: 0.04.'),
} satisfies Record<keyof Tolerances, Field<number>>;

const FILE = { type: 'string', minLength: 1 };
const MODEL_FILES_SCHEMA = {
  type: 'object',
  properties: { vertex: FILE, fragment: FILE },
  required: ['vertex', 'fragment'],
  additionalProperties: false,
};
// A model of the course's own (docs/models.md): its module, the two files, and optionally the lab's starters.
const OWN_MODEL_SCHEMA = {
  type: 'object',
  properties: {
    module: { ...FILE, description: 'A JS module relative to the config; its default export is the model.' },
    vertex: FILE,
    fragment: FILE,
    starters: {
      type: 'object',
      description: "The lab's starting programs, files relative to the config.",
      properties: { vertex: FILE, fragment: FILE },
      required: ['vertex', 'fragment'],
      additionalProperties: false,
    },
  },
  required: ['module', 'vertex', 'fragment'],
  additionalProperties: false,
};

/** The starters of an own model's entry, resolved, or a problem. */
function checkStarters(
  input: unknown,
  at: string,
  problems: Parameters<Field<unknown>['check']>[2],
  resolve: (file: string) => string,
) {
  if (input === undefined) return undefined;
  if (
    !isRecord(input) ||
    typeof input.vertex !== 'string' ||
    typeof input.fragment !== 'string' ||
    !input.vertex ||
    !input.fragment
  )
    return problem(
      problems,
      `${at}.starters`,
      ` must be { "vertex": "<file>", "fragment": "<file>" }, got ${describe(input)}`,
    );
  return { vertex: resolve(input.vertex), fragment: resolve(input.fragment) };
}

function checkModels(
  input: unknown,
  where: string,
  problems: Parameters<Field<unknown>['check']>[2],
  context: Parameters<Field<unknown>['check']>[3],
) {
  if (!isRecord(input) || Object.keys(input).length === 0)
    return problem(
      problems,
      `the config's "${where}"`,
      ` must name at least one of ${SHADING_MODELS.join(', ')}, e.g. { "phong": { "vertex": "phong.vert.glsl", "fragment": "phong.frag.glsl" } }`,
    );
  const models: Partial<Record<ShadingModel, ModelFiles>> = {};
  const before = problems.length;
  for (const [model, files] of Object.entries(input)) {
    const at = `${where}.${model}`;
    const own = isRecord(files) && files.module !== undefined;
    if (own && isBuiltInModel(model)) {
      problem(problems, at, `: ${model} is a built-in model, which takes no "module"`);
      continue;
    }
    if (!isShadingModel(model)) {
      problem(
        problems,
        where,
        `: unknown shading model ${describe(model)}; use ${SHADING_MODELS.join(', ')}, or give a model of the course's own with its "module"`,
      );
      continue;
    }
    if (
      !isRecord(files) ||
      typeof files.vertex !== 'string' ||
      typeof files.fragment !== 'string' ||
      !files.vertex ||
      !files.fragment
    ) {
      problem(problems, at, ` must be { "vertex": "<file>", "fragment": "<file>" }, got ${describe(files)}`);
      continue;
    }
    const keys = own ? ['module', 'vertex', 'fragment', 'starters'] : ['vertex', 'fragment'];
    const extra = Object.keys(files).filter((key) => !keys.includes(key));
    if (extra.length > 0)
      problem(problems, at, `: unknown key ${extra.map(describe).join(', ')}; the keys are ${keys.join(', ')}`);
    models[model] = { vertex: files.vertex, fragment: files.fragment };
    if (own) {
      // The module was loaded (configModels.ts) before this check, so the model is registered by now.
      models[model] = { ...models[model], module: context.resolvePath(files.module as string) };
      const starters = checkStarters(files.starters, at, problems, context.resolvePath);
      if (starters) models[model] = { ...models[model], starters };
    }
  }
  return problems.length === before ? models : undefined;
}

/** The fields of a grading config, in the order its keys are listed. */
export const CONFIG_FIELDS = {
  $schema: {
    description: "This file's JSON Schema, for editors (the package's dist/grading.schema.json); the check ignores it.",
    json: { type: 'string' },
    check: () => undefined,
  } satisfies Field<never>,
  models: {
    description:
      "The graded models and, for each, its two files' names in every submission folder; a model of the course's own names its module too (docs/models.md).",
    json: {
      type: 'object',
      minProperties: 1,
      properties: Object.fromEntries(SHADING_MODELS.map((m) => [m, MODEL_FILES_SCHEMA])),
      additionalProperties: OWN_MODEL_SCHEMA,
    },
    required: true,
    check: checkModels,
  } satisfies Field<Partial<Record<ShadingModel, ModelFiles>>>,
  bindings: {
    description:
      "The course's bindings: which of the package's values each name of the students' programs reads (docs/student-shaders.md); a submission's bindings.json goes over them.",
    json: {
      type: 'object',
      properties: {
        attributes: {
          type: 'object',
          additionalProperties: {
            anyOf: [{ type: 'string' }, { type: 'number' }, { type: 'array', items: { type: 'number' } }],
          },
        },
        uniforms: {
          type: 'object',
          additionalProperties: {
            anyOf: [{ type: 'string' }, { type: 'number' }, { type: 'array', items: { type: 'number' } }],
          },
        },
      },
      additionalProperties: false,
    },
    check(input, _where, problems) {
      const checked = checkBindings('the config', input);
      problems.push(...checked.problems);
      return checked.bindings ?? undefined;
    },
  } satisfies Field<ShaderBindings>,
  scenes: {
    description: 'The pictures every submission draws, for every model: a mesh, a size and the props that draw it.',
    json: { type: 'array', minItems: 1, items: objectSchema(SCENE_FIELDS) },
    required: true,
    check: (input, _where, problems) =>
      Array.isArray(input) && input.length > 0
        ? input
        : problem(
            problems,
            'the config\'s "scenes"',
            ' must be a non-empty array, e.g. [{ "mesh": "teapot", "width": 300, "height": 300 }]',
          ),
  } satisfies Field<unknown[]>,
  tolerances: {
    description: 'The limits of the comparison; each one left out keeps its default.',
    json: objectSchema(TOLERANCE_FIELDS),
    check: nestedObject(TOLERANCE_FIELDS, '{ "maxMeanError": 1 }'),
  } satisfies Field<Partial<Tolerances>>,
  devicePixelRatio: {
    description: 'Device pixels per CSS pixel of the grading browser; default: 1.',
    json: { type: 'number', exclusiveMinimum: 0 },
    check: numberCheck('a positive number', true),
  } satisfies Field<number>,
  points: {
    description: "Each model's points, shared by the scenes that give none of their own; default: 1 per scene.",
    json: POINTS_SCHEMA,
    check: checkPoints,
  } satisfies Field<Partial<Record<ShadingModel, number>>>,
  scoring: {
    description:
      '"pass": a scene earns its points when it passes; "graded": a failing one a share that falls with the mean error; default: "pass".',
    json: { enum: ['pass', 'graded'] },
    check: (input, where, problems) =>
      input === undefined || input === 'pass' || input === 'graded'
        ? input
        : problem(problems, where, ` must be "pass" or "graded", got ${describe(input)}`),
  } satisfies Field<'pass' | 'graded'>,
  timeLimit: {
    description:
      "Seconds of the browser's work (drawing and reading back) one submission may take, all its models and scenes; default: 60.",
    json: { type: 'number', exclusiveMinimum: 0 },
    check: numberCheck('a positive number of seconds', true),
  } satisfies Field<number>,
  mistakes: {
    description:
      "A JS module of the course's own catalogued mistakes (its default export, an array), relative to the config.",
    json: { type: 'string', minLength: 1 },
    check: (input, where, problems, context) =>
      input === undefined
        ? undefined
        : typeof input === 'string' && input !== ''
          ? context.resolvePath(input)
          : problem(problems, where, ` must be the file of a JS module relative to the config, got ${describe(input)}`),
  } satisfies Field<string>,
};
