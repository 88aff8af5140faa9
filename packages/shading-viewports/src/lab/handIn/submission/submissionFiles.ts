// The files of a hand-in, as the grading CLI reads a submission folder (cli/submissions.ts readSubmission): each
// model's vertex and fragment source under the config's file names, and bindings.json with the program's bindings.
import type { ModelFiles } from '../../../grading/configFields';
import type { ShadingModel } from '../../../models/shadingModels';
import type { LabState } from '../../state/LabState';
import { writeZip, type ZipEntry } from './zip';

/** Each model's two file names in a hand-in, as a grading config's `models` gives them. */
export type SubmissionModelFiles = Partial<Record<ShadingModel, ModelFiles>>;

/** The file of a hand-in that holds its bindings (the CLI reads it over the config's bindings). */
export const BINDINGS_FILE = 'bindings.json';

/** A model's file names when the config gives none: `<model>.vert.glsl` and `<model>.frag.glsl`, as the course's config. */
export function defaultModelFiles(model: ShadingModel): ModelFiles {
  return { vertex: `${model}.vert.glsl`, fragment: `${model}.frag.glsl` };
}

/** The endings a hand-in opened without a config may give a model's two files, in the order they are tried. */
const DEFAULT_ENDINGS = [
  ['.vert.glsl', '.frag.glsl'],
  ['.vert', '.frag'],
  ['.vs.glsl', '.fs.glsl'],
  ['.vs', '.fs'],
] as const;

/**
 * The names a model's files may have in a hand-in opened without a config: `defaultModelFiles` first (what the lab
 * downloads), then `<model>.vert` / `.frag`, `<model>.vs.glsl` / `.fs.glsl` and `<model>.vs` / `.fs`.
 */
export function defaultModelFileChoices(model: ShadingModel): ModelFiles[] {
  return DEFAULT_ENDINGS.map(([vertex, fragment]) => ({ vertex: model + vertex, fragment: model + fragment }));
}

/**
 * The files of `state`'s hand-in: for each model of `state.models` that has sources, its vertex and fragment source
 * (UTF-8, as typed) under `models`' names (default: `defaultModelFiles`), then bindings.json (the state's bindings,
 * formatted). Throws when two models' files share a name but not their text.
 */
export function submissionFiles(state: LabState, models: SubmissionModelFiles = {}): ZipEntry[] {
  const encoder = new TextEncoder();
  const texts = new Map<string, string>();
  for (const model of state.models) {
    const sources = state.sources[model];
    if (!sources) continue;
    const names = models[model] ?? defaultModelFiles(model);
    for (const [name, text] of [
      [names.vertex, sources.vertexShader],
      [names.fragment, sources.fragmentShader],
    ] as const) {
      const other = texts.get(name);
      if (other !== undefined && other !== text)
        throw new Error(`two models write ${name} with different sources; give each model its own file names`);
      texts.set(name, text);
    }
  }
  texts.set(BINDINGS_FILE, `${JSON.stringify(state.bindings, null, 2)}\n`);
  return [...texts].map(([name, text]) => ({ name, bytes: encoder.encode(text) }));
}

/** `submissionFiles(state, models)` as the bytes of one zip, dated `date` (default: now). */
export async function submissionZip(
  state: LabState,
  models: SubmissionModelFiles = {},
  date?: Date,
): Promise<Uint8Array> {
  return writeZip(submissionFiles(state, models), date);
}
