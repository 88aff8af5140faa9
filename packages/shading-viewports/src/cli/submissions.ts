import { existsSync, lstatSync, statSync } from 'node:fs';
import { basename, join, resolve } from 'node:path';
import type { ShadingModel } from '../models/shadingModels';
import { EMPTY_SOURCE_WORDS, emptySource } from '../programs/emptySource';
import type { StudentProgram } from '../programs/studentShaders';
import type { GradingConfig } from '../grading/checkGradingConfig';
import { mergeBindings } from '../grading/mergeBindings';
import { UsageError, checkBindingsInput } from './gradingConfig';
import { handedIn, submissionRoot, whatWasFound } from './handInLayout';
import { outputNames } from './outputNames';
import { readSubmissionFile } from './readSubmissionFile';

import type { ModelError } from './ModelError';

export type { ModelError };

/** One student's folder, read: each model's program, or why it has none. */
export interface Submission {
  /** The folder's name, as the student's name in every report. */
  name: string;
  /** The name its pictures and per-format files go under, unique in the class (`outputNames`). */
  outputName: string;
  directory: string;
  programs: Partial<Record<ShadingModel, StudentProgram>>;
  errors: Partial<Record<ShadingModel, ModelError>>;
}

/**
 * The submission folders among the arguments: each argument is a submission (it holds a model's files) or a folder of
 * submissions (each of its sub-folders is one, `__MACOSX/` and dot folders left out; one with neither is a submission
 * itself), in name order. Two submissions of one name, or of names that would write to one output name, are refused.
 */
export function findSubmissionFolders(paths: readonly string[], config: GradingConfig): string[] {
  const files = Object.values(config.models).flatMap((m) => (m ? [m.vertex, m.fragment] : []));
  const holdsFiles = (folder: string) => files.some((file) => existsSync(join(folder, file)));
  const found: string[] = [];
  for (const path of paths) {
    const folder = resolve(path);
    if (!existsSync(folder) || !statSync(folder).isDirectory())
      throw new UsageError(`${path} is not a folder; give submission folders, or a folder of them`);
    if (holdsFiles(folder)) {
      found.push(folder);
      continue;
    }
    const children = handedIn(folder)
      .filter((entry) => entry.isDirectory() && entry.name !== 'node_modules')
      .map((entry) => join(folder, entry.name));
    // A folder with neither a model's files nor sub-folders is one submission (empty, or with the wrong files): graded
    // as such, with a coded error, rather than taken for an empty class.
    found.push(...(children.length > 0 ? children : [folder]));
  }
  const byName = new Map<string, string>();
  for (const folder of found) {
    const name = basename(folder);
    const other = byName.get(name);
    if (other && other !== folder)
      throw new UsageError(`two submissions are named "${name}" (${other} and ${folder}); their results would mix`);
    byName.set(name, folder);
  }
  outputNames([...byName.keys()]);
  return [...byName.values()].sort((a, b) => (basename(a) < basename(b) ? -1 : basename(a) > basename(b) ? 1 : 0));
}

/** `--shard i/n`: the i-th of n shares of the submissions, taking every n-th in name order, so each share is stable. */
export function shardOf<T>(items: readonly T[], shard: { index: number; count: number } | null): T[] {
  if (!shard) return [...items];
  return items.filter((_, i) => i % shard.count === shard.index - 1);
}

/** Reads `--shard i/n`, or throws a UsageError. */
export function parseShard(text: string | undefined): { index: number; count: number } | null {
  if (text === undefined) return null;
  const match = /^(\d+)\/(\d+)$/.exec(text);
  const index = match ? Number(match[1]) : 0;
  const count = match ? Number(match[2]) : 0;
  if (!match || count < 1 || index < 1 || index > count)
    throw new UsageError(`--shard must be i/n with 1 ≤ i ≤ n, such as --shard 2/4, got "${text}"`);
  return { index, count };
}

/**
 * Reads one submission folder: each configured model's two files and the bindings (the config's, its own bindings.json
 * over them), from the folder or, when it holds one folder and nothing else handed in (`submissionRoot`), from that
 * one. What cannot be read safely is a coded error for the models it concerns (`EMPTY_FOLDER`, `OUTSIDE_FOLDER`,
 * `FILE_TOO_LARGE`, `NOT_UTF8`, `BINDINGS_INVALID`, `MISSING_FILES` with what was found instead, `EMPTY_SOURCE` for a
 * source of no code), never a crash or a file's text. `names`: the class's output names (`outputNames`).
 */
export function readSubmission(folder: string, config: GradingConfig, names?: ReadonlyMap<string, string>): Submission {
  const name = basename(folder);
  const outputName = names?.get(name) ?? (outputNames([name]).get(name) as string);
  const named = Object.values(config.models).flatMap((m) => (m ? [m.vertex, m.fragment, 'bindings.json'] : []));
  const { root: directory, prefix } = submissionRoot(folder, named);
  const submission: Submission = { name, outputName, directory, programs: {}, errors: {} };
  const models = Object.keys(config.models) as ShadingModel[];
  const failAll = (error: ModelError) => {
    for (const model of models) submission.errors[model] = error;
    return submission;
  };
  if (handedIn(directory).length === 0) {
    return failAll({
      code: 'EMPTY_FOLDER',
      message: `${name}${prefix ? `/${prefix.slice(0, -1)}` : ''} is an empty folder: nothing was handed in`,
      log: '',
    });
  }
  let bindings = config.bindings;
  if (existsSync(join(directory, 'bindings.json')) || isLink(join(directory, 'bindings.json'))) {
    const text = readSubmissionFile(directory, 'bindings.json');
    if (typeof text !== 'string')
      return failAll(text.code === 'MISSING_FILES' ? { ...text, code: 'BINDINGS_INVALID' } : text);
    try {
      bindings = mergeBindings(config.bindings, checkBindingsInput(`${name}/bindings.json`, JSON.parse(text)));
    } catch (error) {
      // The sentence names the file, never its text: a student may have linked it to any file of the machine.
      const message =
        error instanceof SyntaxError ? `${name}/bindings.json is not valid JSON` : (error as Error).message;
      return failAll({ code: 'BINDINGS_INVALID', message, log: '' });
    }
  }
  for (const [model, files] of Object.entries(config.models) as [
    ShadingModel,
    { vertex: string; fragment: string },
  ][]) {
    const missing = [files.vertex, files.fragment].filter(
      (file) => !existsSync(join(directory, file)) && !isLink(join(directory, file)),
    );
    if (missing.length > 0) {
      const paths = missing.map((file) => `${prefix}${file}`);
      const found = whatWasFound(folder, paths);
      const message = `${name} has no ${paths.join(' and no ')}: the ${model} model is not graded; ${found}`;
      submission.errors[model] = { code: 'MISSING_FILES', message, log: '' };
      continue;
    }
    const vertexShader = readSubmissionFile(directory, files.vertex);
    const fragmentShader = readSubmissionFile(directory, files.fragment);
    if (typeof vertexShader !== 'string' || typeof fragmentShader !== 'string') {
      submission.errors[model] = typeof vertexShader !== 'string' ? vertexShader : (fragmentShader as ModelError);
      continue;
    }
    // A source of no code would leave the viewport to draw something else (the package's own shaders): no marks.
    const empty = [
      [files.vertex, emptySource(vertexShader)],
      [files.fragment, emptySource(fragmentShader)],
    ].filter((pair): pair is [string, 'empty' | 'whitespace' | 'comments'] => pair[1] !== null);
    if (empty.length > 0) {
      const what = empty.map(([file, kind]) => `${name}/${prefix}${file} ${EMPTY_SOURCE_WORDS[kind]}`).join(', and ');
      submission.errors[model] = {
        code: 'EMPTY_SOURCE',
        message: `${what}: the ${model} model earns no points`,
        log: '',
      };
      continue;
    }
    submission.programs[model] = { vertexShader, fragmentShader, bindings };
  }
  return submission;
}

function isLink(path: string): boolean {
  try {
    return lstatSync(path).isSymbolicLink();
  } catch {
    return false;
  }
}
