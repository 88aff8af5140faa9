// A hand-in read back into the lab: the files of a picked folder (names with its folder first, as
// `webkitRelativePath` gives them) or of a zip (readZip), the shader sources and bindings found in them, and every
// problem as a sentence. The checks are the CLI's (cli/submissions.ts readSubmission): its size limit, UTF-8, and its
// validation of bindings.json; `#include` lines are left as written.
import { checkBindings } from '../../../grading/checkBindings';
import { SHADING_MODELS, type ShadingModel } from '../../../models/shadingModels';
import type { ShaderBindings } from '../../../props/bindingVocabulary';
import type { LabSources } from '../../state/LabState';
import type { ModelFiles } from '../../../grading/configFields';
import { BINDINGS_FILE, defaultModelFileChoices, type SubmissionModelFiles } from './submissionFiles';
import type { ZipEntry } from './zip';

/** The largest file a hand-in may hold, in bytes: the CLI's limit (cli/readSubmissionFile.ts), 256 kB. */
export const MAX_SUBMISSION_FILE_BYTES = 256 * 1024;

/** What a hand-in's files hold for the lab. */
export interface SubmissionContents {
  /** Each model's two sources, for the models whose two files were read. */
  sources: Partial<Record<ShadingModel, LabSources>>;
  /** The bindings of bindings.json, or none when it is missing or invalid. */
  bindings: ShaderBindings;
  /** The folder the files were found in (`''` at the top, else ending in `/`). */
  folder: string;
  /** Each thing that could not be read, one sentence each (a missing file, not UTF-8, too large, invalid bindings). */
  problems: string[];
}

/** Paths the hand-in ignores: hidden files and folders (`.DS_Store`, `.git/`) and macOS's `__MACOSX/` copies. */
const ignored = (path: string) => path.split('/').some((part) => part.startsWith('.') || part === '__MACOSX');

/**
 * The folders (`''`, `'a/'`, `'a/b/'`, …) that hold one of `names` (paths inside the hand-in), shallowest first.
 * A hand-in picked a folder above its own, or zipped inside a top folder, still reads.
 */
function foldersHolding(paths: readonly string[], names: readonly string[]): string[] {
  const folders = new Set<string>();
  for (const path of paths) {
    for (const name of names) {
      if (path === name || path.endsWith(`/${name}`)) folders.add(path.slice(0, path.length - name.length));
    }
  }
  return [...folders].sort((a, b) => a.split('/').length - b.split('/').length || (a < b ? -1 : 1));
}

/** Each model's choices of file names: the config's one pair, or `defaultModelFileChoices` for every model. */
function modelFileChoices(models: SubmissionModelFiles | undefined): [ShadingModel, ModelFiles[]][] {
  if (models)
    return (Object.entries(models) as [ShadingModel, ModelFiles | undefined][]).flatMap(([model, names]) =>
      names ? [[model, [names]] as [ShadingModel, ModelFiles[]]] : [],
    );
  return SHADING_MODELS.map((model) => [model, defaultModelFileChoices(model)]);
}

/** The names a hand-in's shader files are looked for under, in words: the config's, or the default choices. */
export function lookedFor(models?: SubmissionModelFiles): string {
  const given = models && Object.keys(models).length > 0 ? models : undefined;
  return modelFileChoices(given)
    .map(([, options]) => {
      const [first, ...rest] = options.map((names) => `${names.vertex} and ${names.fragment}`);
      return rest.length > 0 ? `${first} (or ${rest.join(', or ')})` : first;
    })
    .join('; ');
}

/** The files a pick held, in words: all of them up to 8, else the first 8 and how many more. */
export function seenFiles(paths: readonly string[]): string {
  if (paths.length === 0) return 'no files (hidden files and __MACOSX/ are left out)';
  const shown = paths.slice(0, 8).join(', ');
  return `the ${paths.length} file${paths.length === 1 ? '' : 's'} picked (${shown}${paths.length > 8 ? `, and ${paths.length - 8} more` : ''})`;
}

/** The text of one file, or the sentence of why it has none. */
function readText(name: string, bytes: Uint8Array): string | { problem: string } {
  if (bytes.byteLength > MAX_SUBMISSION_FILE_BYTES) {
    return {
      problem: `${name} has ${bytes.byteLength} bytes, more than the ${MAX_SUBMISSION_FILE_BYTES} a file of a hand-in may have; hand in the shader's text only.`,
    };
  }
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    return { problem: `${name} holds bytes that are not UTF-8 text; save it as UTF-8 and pick it again.` };
  }
}

/**
 * The sources and bindings in a hand-in's `files`. With `models` (a grading config's file names), each of its
 * models is expected and a missing file is a problem; without (or with none), every model whose files are there under
 * one of its default names (`defaultModelFileChoices`: `<model>.vert.glsl`, `<model>.vert`…) is read, and one with a
 * single file is a problem. Found no shader file, the problem names the files seen and the names looked for. The files may sit in a top folder (or deeper); two
 * hand-ins in one pick are a problem, and the shallowest (then first by name) is read.
 */
export function readSubmissionFiles(files: readonly ZipEntry[], models?: SubmissionModelFiles): SubmissionContents {
  const given = models && Object.keys(models).length > 0 ? models : undefined;
  const choices = modelFileChoices(given);
  const byPath = new Map<string, Uint8Array>();
  for (const file of files) {
    const path = file.name.replace(/\\/g, '/').replace(/^(\.\/)+/, '');
    if (!ignored(path)) byPath.set(path, file.bytes);
  }
  const contents: SubmissionContents = { sources: {}, bindings: {}, folder: '', problems: [] };
  const shaderNames = choices.flatMap(([, options]) => options.flatMap((names) => [names.vertex, names.fragment]));
  const folders = foldersHolding([...byPath.keys()], shaderNames);
  if (folders.length === 0) {
    contents.problems.push(
      `No shader files were found among ${seenFiles([...byPath.keys()])}: the lab looks for ${lookedFor(given)}; pick the folder (or zip) that holds them.`,
    );
    return contents;
  }
  const folder = folders[0] as string;
  const depth = folder.split('/').length;
  const others = folders.filter((other) => other !== folder && other.split('/').length === depth);
  if (others.length > 0)
    contents.problems.push(
      `These files hold more than one hand-in (${[folder, ...others].join(', ')}); ${folder} was read, pick one student's folder to read another.`,
    );
  contents.folder = folder;
  for (const [model, options] of choices) {
    // The first pair of names that has a file there (without a config, a model may use any of its choices).
    const names = options.find((o) => byPath.has(folder + o.vertex) || byPath.has(folder + o.fragment)) ?? options[0]!;
    const present = [names.vertex, names.fragment].filter((name) => byPath.has(folder + name));
    if (present.length < 2) {
      if (given || present.length === 1) {
        const missing = [names.vertex, names.fragment]
          .filter((name) => !present.includes(name))
          .map((name) => folder + name);
        contents.problems.push(
          `${missing.join(' and ')} ${missing.length > 1 ? 'are' : 'is'} missing, so the ${model} model has no program; add ${missing.length > 1 ? 'them' : 'it'} and pick the files again.`,
        );
      }
      continue;
    }
    const vertexShader = readText(folder + names.vertex, byPath.get(folder + names.vertex) as Uint8Array);
    const fragmentShader = readText(folder + names.fragment, byPath.get(folder + names.fragment) as Uint8Array);
    for (const text of [vertexShader, fragmentShader])
      if (typeof text !== 'string') contents.problems.push(text.problem);
    if (typeof vertexShader === 'string' && typeof fragmentShader === 'string')
      contents.sources[model] = { vertexShader, fragmentShader };
  }
  const bindingsBytes = byPath.get(folder + BINDINGS_FILE);
  if (bindingsBytes) {
    const text = readText(folder + BINDINGS_FILE, bindingsBytes);
    if (typeof text !== 'string') contents.problems.push(text.problem);
    else {
      let json: unknown = undefined;
      try {
        json = JSON.parse(text);
      } catch {
        contents.problems.push(`${folder + BINDINGS_FILE} is not valid JSON; fix it and pick the files again.`);
      }
      if (json !== undefined) {
        const { bindings, problems } = checkBindings(folder + BINDINGS_FILE, json);
        if (bindings) contents.bindings = bindings;
        for (const p of problems) contents.problems.push(`${p.message}; fix it and pick the files again.`);
      }
    }
  }
  return contents;
}
