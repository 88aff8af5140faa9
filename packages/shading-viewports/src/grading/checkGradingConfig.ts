import type { ShadingModel } from '../models/shadingModels';
import { describe, isRecord } from '../props/describe';
import type { ShaderBindings } from '../props/bindingVocabulary';
import { CONFIG_FIELDS, type GradingScene, type ModelFiles } from './configFields';
import { SCENE_FIELDS } from './sceneFields';
import { checkObject, objectSchema, type CheckContext, type ConfigProblem, type JsonSchema } from './schema';
import { DEFAULT_TOLERANCES, type Tolerances } from './tolerances';

/** A course's grading configuration, checked, its defaults filled in. */
export interface GradingConfig {
  /** The config file's folder (or URL): relative mesh paths resolve against it. */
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
  /** Seconds of the browser's work one submission may take, all its models and scenes (an endless loop ends there). */
  timeLimit: number;
  /** A JS module of the course's own catalogued mistakes (its default export, an array), resolved; or null. */
  mistakes: string | null;
}

/** A config checked: the config, or null with every problem found (each a sentence a person reads). */
export type CheckedGradingConfig =
  { config: GradingConfig; problems: [] } | { config: null; problems: ConfigProblem[] };

/**
 * Checks a parsed grading config (CONFIG_FIELDS says each key): `models`, `bindings`, `scenes` (each a built-in mesh or
 * a file relative to the config, a size in CSS pixels, and the component's props that draw it), and the optional rest,
 * filling the defaults. Throws nothing: every mistake is a problem. `resolvePath` makes a file of the config a path
 * (the CLI) or a URL (the lab).
 */
export function checkGradingConfig(
  input: unknown,
  directory: string,
  resolvePath: (file: string) => string,
): CheckedGradingConfig {
  const problems: ConfigProblem[] = [];
  const fail = (): CheckedGradingConfig => ({ config: null, problems });
  if (!isRecord(input)) {
    const message = `the config must be a JSON object with "models" and "scenes", got ${describe(input)}`;
    problems.push({ kind: 'config', name: '', message });
    return fail();
  }
  const context: CheckContext = { resolvePath };
  const top = checkObject(CONFIG_FIELDS, input, 'the config', (key) => key, problems, context);
  const scenes: GradingScene[] = [];
  if (Array.isArray(input.scenes)) {
    input.scenes.forEach((scene: unknown, index) => {
      const where = `scenes[${index}]`;
      if (!isRecord(scene)) {
        const example = '{ "mesh": "teapot", "width": 300, "height": 300 }';
        const message = `${where} must be an object such as ${example}, got ${describe(scene)}`;
        problems.push({ kind: 'config', name: where, message });
        return;
      }
      const values = checkObject(SCENE_FIELDS, scene, where, (key) => `${where}.${key}`, problems, context);
      if (values) scenes.push({ ...values, name: values.name ?? `scene ${index + 1}`, hidden: values.hidden ?? false });
    });
  }
  const names = new Set<string>();
  for (const { name } of scenes) {
    if (names.has(name)) {
      const message = `two scenes are named ${describe(name)}; give each scene its own name`;
      problems.push({ kind: 'config', name: 'scenes', message });
    }
    names.add(name);
  }
  if (!top || problems.length > 0) return fail();
  return {
    config: {
      directory,
      models: top.models,
      bindings: top.bindings ?? {},
      scenes,
      tolerances: { ...DEFAULT_TOLERANCES, ...top.tolerances },
      devicePixelRatio: top.devicePixelRatio ?? 1,
      points: top.points ?? {},
      scoring: top.scoring ?? 'pass',
      timeLimit: top.timeLimit ?? 60,
      mistakes: top.mistakes ?? null,
    },
    problems: [],
  };
}

/** The JSON Schema of a grading config (draft 2020-12): its keys, their sentences, and what each may hold. */
export function gradingJsonSchema(): JsonSchema {
  return {
    $schema: 'https://json-schema.org/draft/2020-12/schema',
    title: 'shading-viewports grading config',
    ...objectSchema(
      CONFIG_FIELDS,
      'The config of `npx shading-viewports grade --config` and of the lab (docs/grading.md).',
    ),
  };
}
