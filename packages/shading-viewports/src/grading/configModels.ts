// The models of a course's own that a grading config names by a module ("models": { "toon": { "module": "toon.mjs",
// … } }): loaded before the config is checked, so that the rest of the config (points, scenes' uniforms) knows them.
// The same code runs in the CLI (Node imports a file) and in the lab (a browser imports a URL, under its origin rule).
import { defineShadingModel, registerShadingModel } from '../models/defineShadingModel';
import type { AnyCustomShadingModel, ShadingModelDefinition } from '../models/ModelDefinition';
import { describe, isRecord } from '../props/describe';
import { problem, type ConfigProblem } from './schema';

/** The `models` entries of a parsed config that name a module: the model's name and the module as written. */
export function configModules(input: unknown): { name: string; module: unknown }[] {
  if (!isRecord(input) || !isRecord(input.models)) return [];
  return Object.entries(input.models)
    .filter(([, files]) => isRecord(files) && files.module !== undefined)
    .map(([name, files]) => ({ name, module: (files as Record<string, unknown>).module }));
}

// A module's default export may be a definition (a plain object) rather than a model: it is made once per object, so
// that loading the same module again (a second config of one course, in one page) registers the same model.
const made = new WeakMap<object, AnyCustomShadingModel>();

/** The model a module exports by default: a model made by `defineShadingModel`, or a definition made into one. */
function modelOf(exported: unknown): AnyCustomShadingModel {
  if (isRecord(exported) && exported.kind === 'shading-model') return exported as unknown as AnyCustomShadingModel;
  if (!isRecord(exported))
    throw new TypeError(`its default export must be a shading model or its definition, got ${describe(exported)}`);
  let model = made.get(exported);
  if (!model) {
    model = defineShadingModel(exported as unknown as ShadingModelDefinition<object>) as AnyCustomShadingModel;
    made.set(exported, model);
  }
  return model;
}

/** How a config's modules are found and loaded: a path (Node) or a URL (a browser), and the import of it. */
export interface ModuleLoader {
  /** The module's path or URL from its name in the config; throws an Error with the sentence when it may not be loaded. */
  resolve(module: string): string;
  /** Imports it (`import()`), resolving to its namespace. */
  load(resolved: string): Promise<{ default?: unknown }>;
}

/**
 * Loads and registers every model a parsed config names by a module (`registerShadingModel`), each checked: the module
 * loads, its default export is a model (or a definition of one) and its name is the config's key. Returns the models,
 * or the problems found, each a sentence.
 */
export async function loadConfigModels(
  input: unknown,
  loader: ModuleLoader,
): Promise<{ models: AnyCustomShadingModel[]; problems: ConfigProblem[] }> {
  const problems: ConfigProblem[] = [];
  const models: AnyCustomShadingModel[] = [];
  for (const { name, module } of configModules(input)) {
    const where = `models.${name}.module`;
    if (typeof module !== 'string' || module === '') {
      problem(problems, where, ` must be the file of a JS module relative to the config, got ${describe(module)}`);
      continue;
    }
    let model: AnyCustomShadingModel;
    try {
      const resolved = loader.resolve(module);
      let loaded: { default?: unknown };
      try {
        loaded = await loader.load(resolved);
      } catch (error) {
        throw new Error(`the module ${resolved} cannot be loaded: ${(error as Error).message.split('\n')[0]}`);
      }
      try {
        model = modelOf(loaded.default);
      } catch (error) {
        throw new Error(`the module ${resolved}: ${(error as Error).message.replace(/^shading-viewports: /, '')}`);
      }
      if (model.name !== name)
        throw new Error(`the module ${resolved} exports the model "${model.name}"; name the entry after it`);
      registerShadingModel(model);
    } catch (error) {
      problem(problems, `models.${name}`, `: ${(error as Error).message.replace(/^shading-viewports: /, '')}`);
      continue;
    }
    models.push(model);
  }
  return { models, problems };
}
