import { SHADING_MODELS, isShadingModel, type ShadingModel } from '../models/shadingModels';
import { PRIMITIVE_NAMES, isPrimitiveName } from '../mesh/primitives/primitives';
import { describe, isRecord } from '../props/describe';
import { resolveProps } from '../props/resolveProps';
import { PROP_TABLE } from '../props/propTable';
import type { ShaderBindings } from '../props/bindingVocabulary';

/** A mistake in how the CLI was called or configured: exit code 2, with this sentence. */
export class UsageError extends Error {
  override readonly name = 'UsageError';
}

/** Where a model's two files are, in each submission folder. */
export interface ModelFiles {
  vertex: string;
  fragment: string;
}

/** One picture every submission draws, for every model. */
export interface GradingScene {
  name: string;
  /** A built-in mesh name, or an absolute path to a mesh file. */
  mesh: string;
  /** CSS pixels of each viewport (may be fractional). */
  width: number;
  height: number;
  light?: unknown;
  material?: unknown;
  rotation?: unknown;
  zoom?: unknown;
  scale?: unknown;
  normalMatrix?: unknown;
  background?: unknown;
  /** This scene's points in every model, or per model; default: a share of the model's points. */
  points?: number | Partial<Record<ShadingModel, number>>;
  /** Graded, but its result shown to students only after the due date (where the system can). */
  hidden: boolean;
}

/** The limits of the comparison (those of compareWithReference). */
export interface Tolerances {
  tolerance: number;
  maxMeanError: number;
  maxOffFraction: number;
  minComparedFraction: number;
}

/** A course's grading configuration, checked. */
export interface GradingConfig {
  /** The config file's folder: relative mesh paths resolve against it. */
  directory: string;
  models: Partial<Record<ShadingModel, ModelFiles>>;
  bindings: ShaderBindings;
  scenes: GradingScene[];
  tolerances: Tolerances;
  devicePixelRatio: number;
  /** Each model's points, shared by the scenes that give none of their own; default: 1 per scene. */
  points: Partial<Record<ShadingModel, number>>;
  /** `'pass'`: a scene earns its points when it passes; `'graded'`: a failing one a share that falls with the mean error. */
  scoring: 'pass' | 'graded';
  /** Seconds one submission may take, all its models and scenes (an endless loop ends there). */
  timeLimit: number;
  /** A JS module of the course's own catalogued mistakes (its default export, an array), absolute; or null. */
  mistakes: string | null;
}

const DEFAULT_TOLERANCES: Tolerances = {
  tolerance: 2,
  maxMeanError: 1,
  maxOffFraction: 0.005,
  minComparedFraction: 0.04,
};
const SCENE_KEYS = [
  'name',
  'mesh',
  'width',
  'height',
  'light',
  'material',
  'rotation',
  'zoom',
  'scale',
  'normalMatrix',
  'background',
  'points',
  'hidden',
];
const TOP_KEYS = [
  'models',
  'bindings',
  'scenes',
  'tolerances',
  'devicePixelRatio',
  'points',
  'scoring',
  'timeLimit',
  'mistakes',
];

function positive(value: unknown): value is number {
  return typeof value === 'number' && Number.isFinite(value) && value > 0;
}

function unknownKeys(where: string, record: Record<string, unknown>, known: readonly string[]): void {
  const extra = Object.keys(record).filter((key) => !known.includes(key));
  if (extra.length > 0)
    throw new UsageError(`${where}: unknown key ${extra.map(describe).join(', ')}; the keys are ${known.join(', ')}`);
}

/** The `bindings` of a config or a submission's bindings.json, checked by the `shaders` prop's own validation. */
export function checkBindingsInput(where: string, input: unknown): ShaderBindings {
  if (input === undefined) return {};
  const errors: string[] = [];
  const resolved = PROP_TABLE.shaders.resolve(
    { phong: { vertexShader: 'x', fragmentShader: 'x', bindings: input } },
    errors,
  );
  if (errors.length > 0)
    throw new UsageError(
      `${where}: ${errors.map((e) => e.replace(/^shaders\.phong\.bindings/, 'bindings')).join('; ')}`,
    );
  return resolved.phong?.bindings ?? {};
}

function checkScene(input: unknown, index: number, resolvePath: (file: string) => string): GradingScene {
  const where = `scenes[${index}]`;
  if (!isRecord(input))
    throw new UsageError(
      `${where} must be an object such as { "mesh": "teapot", "width": 300, "height": 300 }, got ${describe(input)}`,
    );
  unknownKeys(where, input, SCENE_KEYS);
  const { mesh, width, height } = input;
  if (typeof mesh !== 'string' || mesh === '')
    throw new UsageError(
      `${where}.mesh must be a built-in mesh (${PRIMITIVE_NAMES.join(', ')}) or a file relative to the config, got ${describe(mesh)}`,
    );
  if (!positive(width) || !positive(height))
    throw new UsageError(
      `${where}: width and height must be positive numbers of CSS pixels, got ${describe(width)} x ${describe(height)}`,
    );
  // The scene's values are the component's props: the component's own validation says what is wrong.
  const { errors } = resolveProps({
    light: input.light,
    material: input.material,
    rotation: input.rotation,
    zoom: input.zoom,
    scale: input.scale,
    normalMatrix: input.normalMatrix,
    background: input.background,
  });
  if (errors.length > 0) throw new UsageError(`${where}: ${errors.join('; ')}`);
  const name = typeof input.name === 'string' && input.name !== '' ? input.name : `scene ${index + 1}`;
  if (input.hidden !== undefined && typeof input.hidden !== 'boolean')
    throw new UsageError(`${where}.hidden must be true or false, got ${describe(input.hidden)}`);
  const scene: GradingScene = {
    name,
    mesh: isPrimitiveName(mesh) ? mesh : resolvePath(mesh),
    width,
    height,
    hidden: input.hidden === true,
  };
  if (input.points !== undefined)
    scene.points =
      typeof input.points === 'number' && input.points >= 0
        ? input.points
        : checkPoints(`${where}.points`, input.points);
  for (const key of ['light', 'material', 'rotation', 'zoom', 'scale', 'normalMatrix', 'background'] as const) {
    if (input[key] !== undefined) scene[key] = input[key];
  }
  return scene;
}

/**
 * Checks a parsed grading config: `models` (per model, the vertex and fragment file names of each submission),
 * `bindings`, `scenes` (each a built-in mesh or a file relative to the config, a size in CSS pixels, and optional
 * light, material, rotation, zoom, scale, normalMatrix, background as the component's props), optional `tolerances`
 * and `devicePixelRatio`. Every mistake is a UsageError with a sentence.
 */
export function checkGradingConfig(
  input: unknown,
  directory: string,
  resolvePath: (file: string) => string,
): GradingConfig {
  if (!isRecord(input))
    throw new UsageError(`the config must be a JSON object with "models" and "scenes", got ${describe(input)}`);
  unknownKeys('the config', input, TOP_KEYS);
  if (!isRecord(input.models) || Object.keys(input.models).length === 0) {
    throw new UsageError(
      `the config's "models" must name at least one of ${SHADING_MODELS.join(', ')}, e.g. { "phong": { "vertex": "phong.vert.glsl", "fragment": "phong.frag.glsl" } }`,
    );
  }
  const models: Partial<Record<ShadingModel, ModelFiles>> = {};
  for (const [model, files] of Object.entries(input.models)) {
    if (!isShadingModel(model))
      throw new UsageError(`models: unknown shading model ${describe(model)}; use ${SHADING_MODELS.join(', ')}`);
    if (
      !isRecord(files) ||
      typeof files.vertex !== 'string' ||
      typeof files.fragment !== 'string' ||
      !files.vertex ||
      !files.fragment
    ) {
      throw new UsageError(
        `models.${model} must be { "vertex": "<file>", "fragment": "<file>" }, got ${describe(files)}`,
      );
    }
    unknownKeys(`models.${model}`, files, ['vertex', 'fragment']);
    models[model] = { vertex: files.vertex, fragment: files.fragment };
  }
  const bindings = checkBindingsInput('the config', input.bindings);
  if (!Array.isArray(input.scenes) || input.scenes.length === 0)
    throw new UsageError(
      'the config\'s "scenes" must be a non-empty array, e.g. [{ "mesh": "teapot", "width": 300, "height": 300 }]',
    );
  const scenes = input.scenes.map((scene, i) => checkScene(scene, i, resolvePath));
  const names = new Set<string>();
  for (const scene of scenes) {
    if (names.has(scene.name))
      throw new UsageError(`two scenes are named ${describe(scene.name)}; give each scene its own name`);
    names.add(scene.name);
  }
  const tolerances = { ...DEFAULT_TOLERANCES };
  if (input.tolerances !== undefined) {
    if (!isRecord(input.tolerances))
      throw new UsageError(
        `tolerances must be an object such as { "maxMeanError": 1 }, got ${describe(input.tolerances)}`,
      );
    unknownKeys('tolerances', input.tolerances, Object.keys(DEFAULT_TOLERANCES));
    for (const [key, value] of Object.entries(input.tolerances)) {
      if (typeof value !== 'number' || !Number.isFinite(value) || value < 0)
        throw new UsageError(`tolerances.${key} must be a number of 0 or more, got ${describe(value)}`);
      tolerances[key as keyof Tolerances] = value;
    }
  }
  const devicePixelRatio = input.devicePixelRatio ?? 1;
  if (!positive(devicePixelRatio))
    throw new UsageError(`devicePixelRatio must be a positive number, got ${describe(devicePixelRatio)}`);
  const points = input.points === undefined ? {} : checkPoints('points', input.points);
  const scoring = input.scoring ?? 'pass';
  if (scoring !== 'pass' && scoring !== 'graded')
    throw new UsageError(`scoring must be "pass" or "graded", got ${describe(scoring)}`);
  const timeLimit = input.timeLimit ?? 60;
  if (!positive(timeLimit))
    throw new UsageError(`timeLimit must be a positive number of seconds, got ${describe(timeLimit)}`);
  if (input.mistakes !== undefined && (typeof input.mistakes !== 'string' || input.mistakes === ''))
    throw new UsageError(
      `mistakes must be the file of a JS module relative to the config, got ${describe(input.mistakes)}`,
    );
  const mistakes = typeof input.mistakes === 'string' ? resolvePath(input.mistakes) : null;
  return { directory, models, bindings, scenes, tolerances, devicePixelRatio, points, scoring, timeLimit, mistakes };
}

function checkPoints(where: string, input: unknown): Partial<Record<ShadingModel, number>> {
  if (!isRecord(input))
    throw new UsageError(`${where} must be points per model such as { "phong": 10 }, got ${describe(input)}`);
  const points: Partial<Record<ShadingModel, number>> = {};
  for (const [model, value] of Object.entries(input)) {
    if (!isShadingModel(model))
      throw new UsageError(`${where}: unknown shading model ${describe(model)}; use ${SHADING_MODELS.join(', ')}`);
    if (typeof value !== 'number' || !Number.isFinite(value) || value < 0)
      throw new UsageError(`${where}.${model} must be a number of 0 or more, got ${describe(value)}`);
    points[model] = value;
  }
  return points;
}

/** A config's bindings with a submission's own (its bindings.json) over them, name by name. */
export function mergeBindings(course: ShaderBindings, own: ShaderBindings): ShaderBindings {
  return { attributes: { ...course.attributes, ...own.attributes }, uniforms: { ...course.uniforms, ...own.uniforms } };
}
