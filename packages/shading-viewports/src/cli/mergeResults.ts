import { cpSync, existsSync, mkdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { UsageError } from './gradingConfig';
import { writeOutputs } from './grade';
import type { GradingResults } from './gradingResults';

/** Reads a shard's results.json, or throws a UsageError that names it. */
function readResults(folder: string): GradingResults {
  const file = join(folder, 'results.json');
  if (!existsSync(file)) throw new UsageError(`${folder} has no results.json: give the --out folders of the shards`);
  let results: GradingResults & { fault?: { code: string; message: string } };
  try {
    results = JSON.parse(readFileSync(file, 'utf8')) as typeof results;
  } catch (error) {
    throw new UsageError(`${file} is not valid JSON: ${(error as Error).message}`);
  }
  // A shard the grader could not run graded no one: merged, its students would vanish from the class.
  if (results.fault)
    throw new UsageError(
      `${folder} was not graded (${results.fault.code}: ${results.fault.message}); grade that shard again, then merge`,
    );
  return results;
}

/**
 * `shading-viewports merge <shard folders…> --out <dir>`: one results.json, junit.xml and report.html for the whole
 * class from the shards' --out folders (their pictures are copied along). The shards must have graded the same scenes,
 * and no submission twice.
 */
export function mergeResults(folders: readonly string[], out: string): GradingResults {
  if (folders.length === 0)
    throw new UsageError('merge needs the --out folders of the shards, e.g. merge shard-1 shard-2 --out all');
  const target = resolve(out);
  const all = folders.map((folder) => ({ folder: resolve(folder), results: readResults(folder) }));
  const scenes = JSON.stringify(all[0]!.results.scenes);
  const seen = new Map<string, string>();
  for (const { folder, results } of all) {
    if (JSON.stringify(results.scenes) !== scenes)
      throw new UsageError(`${folder} graded other scenes than ${all[0]!.folder}; merge shards of one config only`);
    for (const submission of results.submissions) {
      const other = seen.get(submission.name);
      if (other)
        throw new UsageError(
          `${submission.name} is in ${other} and in ${folder}; each submission must be in one shard only`,
        );
      seen.set(submission.name, folder);
    }
  }
  mkdirSync(target, { recursive: true });
  for (const { folder } of all) {
    if (folder !== target && existsSync(join(folder, 'pictures')))
      cpSync(join(folder, 'pictures'), join(target, 'pictures'), { recursive: true });
  }
  const submissions = all
    .flatMap(({ results }) => results.submissions)
    .sort((a, b) => (a.name < b.name ? -1 : a.name > b.name ? 1 : 0));
  const merged: GradingResults = {
    passed: submissions.every((s) => s.passed),
    scenes: all[0]!.results.scenes,
    shard: null,
    submissions,
  };
  writeOutputs(target, merged);
  return merged;
}
