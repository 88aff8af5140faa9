// The CLI's side of a config's own models (docs/models.md): each module imported by Node from next to the config and
// registered before the config is checked, its mistakes added to the catalogue, and what the grading page needs of it.
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { Mistake } from '../diagnosis/Mistake';
import type { GradingConfig } from '../grading/checkGradingConfig';
import { loadConfigModels } from '../grading/configModels';
import type { AnyCustomShadingModel } from '../models/ModelDefinition';
import { UsageError, checkGradingConfig, usageError } from './gradingConfig';

/** What the grading page makes of a model of a course's own: everything but its reference, which runs in Node. */
export type PageModel = Pick<
  AnyCustomShadingModel,
  'name' | 'label' | 'vertexShader' | 'fragmentShader' | 'bindings' | 'uniforms'
>;

/** A config file read: its JSON, parsed, and its folder. */
function readConfigJson(file: string): { parsed: unknown; directory: string } {
  let text: string;
  try {
    text = readFileSync(file, 'utf8');
  } catch {
    throw new UsageError(`the config ${file} cannot be read`);
  }
  try {
    return { parsed: JSON.parse(text), directory: dirname(resolve(file)) };
  } catch (error) {
    throw new UsageError(`the config ${file} is not valid JSON: ${(error as Error).message}`);
  }
}

/**
 * Reads the config file, imports and registers the models it names by a module (relative to the config), then checks
 * it; every mistake is a UsageError with its sentences.
 */
export async function loadGradingConfig(
  file: string,
): Promise<{ config: GradingConfig; models: AnyCustomShadingModel[] }> {
  const { parsed, directory } = readConfigJson(file);
  const { models, problems } = await loadConfigModels(parsed, {
    resolve: (module) => resolve(directory, module),
    load: (path) => import(/* @vite-ignore */ pathToFileURL(path).href) as Promise<{ default?: unknown }>,
  });
  if (problems.length > 0) throw usageError(problems);
  return { config: checkGradingConfig(parsed, directory, (path) => resolve(directory, path)), models };
}

/** The models' catalogued mistakes, as entries of the diagnosis's catalogue (each tried for its own model only). */
export function modelMistakes(models: readonly AnyCustomShadingModel[]): Mistake[] {
  return models.flatMap((model) =>
    model.mistakes.map((m) => ({
      id: m.id,
      description: m.description,
      models: [model.name],
      choices: {},
      reference: m.reference,
    })),
  );
}

/** The parts of each model that the grading page defines it from (plain data, for `page.evaluate`). */
export function pageModels(models: readonly AnyCustomShadingModel[]): PageModel[] {
  return models.map(({ name, label, vertexShader, fragmentShader, bindings, uniforms }) => ({
    name,
    label,
    vertexShader,
    fragmentShader,
    ...(bindings && { bindings }),
    uniforms,
  }));
}
