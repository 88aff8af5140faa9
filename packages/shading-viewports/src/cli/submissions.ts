import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { basename, join, resolve } from 'node:path';
import type { ShadingModel } from '../models/shadingModels';
import type { StudentProgram } from '../programs/studentShaders';
import { UsageError, checkBindingsInput, mergeBindings, type GradingConfig } from './gradingConfig';

/** Why a model of a submission cannot be graded, as results.json reports it. */
export interface ModelError {
  code: string;
  message: string;
  log: string;
}

/** One student's folder, read: each model's program, or why it has none. */
export interface Submission {
  name: string;
  directory: string;
  programs: Partial<Record<ShadingModel, StudentProgram>>;
  errors: Partial<Record<ShadingModel, ModelError>>;
}

/**
 * The submission folders among the arguments: each argument is a submission (it holds a model's files) or a folder of
 * submissions (each of its sub-folders is one), in name order. Two submissions of one name are refused.
 */
export function findSubmissionFolders(paths: readonly string[], config: GradingConfig): string[] {
  const files = Object.values(config.models).flatMap((m) => [m.vertex, m.fragment]);
  const holdsFiles = (folder: string) => files.some((file) => existsSync(join(folder, file)));
  const found: string[] = [];
  for (const path of paths) {
    const folder = resolve(path);
    if (!existsSync(folder) || !statSync(folder).isDirectory()) throw new UsageError(`${path} is not a folder; give submission folders, or a folder of them`);
    if (holdsFiles(folder)) {
      found.push(folder);
      continue;
    }
    const children = readdirSync(folder, { withFileTypes: true })
      .filter((entry) => entry.isDirectory() && !entry.name.startsWith('.') && entry.name !== 'node_modules')
      .map((entry) => join(folder, entry.name));
    found.push(...children);
  }
  const byName = new Map<string, string>();
  for (const folder of found) {
    const name = basename(folder);
    const other = byName.get(name);
    if (other && other !== folder) throw new UsageError(`two submissions are named "${name}" (${other} and ${folder}); their results would mix`);
    byName.set(name, folder);
  }
  if (byName.size === 0) throw new UsageError(`no submission folders in ${paths.join(', ')}`);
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
  if (!match || count < 1 || index < 1 || index > count) throw new UsageError(`--shard must be i/n with 1 ≤ i ≤ n, such as --shard 2/4, got "${text}"`);
  return { index, count };
}

/** Reads one submission folder: each configured model's two files and the bindings (the config's, its own bindings.json over them). */
export function readSubmission(directory: string, config: GradingConfig): Submission {
  const name = basename(directory);
  const submission: Submission = { name, directory, programs: {}, errors: {} };
  let bindings = config.bindings;
  const ownFile = join(directory, 'bindings.json');
  if (existsSync(ownFile)) {
    try {
      bindings = mergeBindings(config.bindings, checkBindingsInput(`${name}/bindings.json`, JSON.parse(readFileSync(ownFile, 'utf8'))));
    } catch (error) {
      const message = error instanceof SyntaxError ? `${name}/bindings.json is not valid JSON: ${error.message}` : (error as Error).message;
      for (const model of Object.keys(config.models) as ShadingModel[]) submission.errors[model] = { code: 'BINDINGS_INVALID', message, log: '' };
      return submission;
    }
  }
  for (const [model, files] of Object.entries(config.models) as [ShadingModel, { vertex: string; fragment: string }][]) {
    const missing = [files.vertex, files.fragment].filter((file) => !existsSync(join(directory, file)));
    if (missing.length > 0) {
      submission.errors[model] = { code: 'MISSING_FILES', message: `${name} has no ${missing.join(' and no ')}: the ${model} model is not graded`, log: '' };
      continue;
    }
    submission.programs[model] = {
      vertexShader: readFileSync(join(directory, files.vertex), 'utf8'),
      fragmentShader: readFileSync(join(directory, files.fragment), 'utf8'),
      bindings,
    };
  }
  return submission;
}
