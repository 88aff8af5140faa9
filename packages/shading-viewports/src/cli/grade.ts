import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { basename, dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { BufferGeometry } from 'three';
import { MISTAKE_CATALOGUE } from '../diagnosis/mistakeCatalogue';
import { isPrimitiveName } from '../mesh/primitives/primitives';
import { loadMesh } from '../mesh/loadMesh';
import { startChromiumSession } from './startChromiumSession';
import { gradeClass } from './gradeClass';
import type { GradingContext } from './GradingContext';
import type { GradingConfig } from '../grading/checkGradingConfig';
import type { GradingScene } from '../grading/configFields';
import { UsageError, checkGradingConfig } from './gradingConfig';
import { openGradingPage } from './gradingPage';
import { notJudgedWarnings } from './notJudgedWarnings';
import { junitXml, summaryLines, type GradingResults, type SubmissionResult } from './gradingResults';
import { startGradingServer } from './gradingServer';
import { loadCourseMistakes } from './loadCourseMistakes';
import { loadGradingConfig, modelMistakes, pageModels } from './courseModels';
import { createReferenceCache } from './createReferenceCache';
import { reportHtml } from './reportHtml';
import { findSubmissionFolders, parseShard, shardOf } from './submissions';
import { outputNames } from './outputNames';
import { scenePoints } from './scenePoints';
import type { ShadingModel } from '../models/shadingModels';
import { parseFormats } from './formats/parseFormats';
import { writeFormats } from './formats/writeFormats';
import { writeFaultOutputs } from './formats/writeFaultOutputs';
import { GraderFault } from './GraderFault';

/** What `shading-viewports grade` was asked to do. */
export interface GradeOptions {
  folders: string[];
  config: string;
  out: string;
  shard?: string;
  /** `--format` values: `gradescope`, `prairielearn`, `github-classroom`, each optionally `=<file>`. */
  formats?: string[];
  /** Submissions graded at once, each on its own page of the one browser, default: 1. */
  jobs?: number;
  /** Where progress lines go, default: stdout. */
  log?: (line: string) => void;
}

/** Reads and checks the config file (a UsageError with a sentence for anything wrong). */
export function readGradingConfig(file: string): GradingConfig {
  let text: string;
  try {
    text = readFileSync(file, 'utf8');
  } catch {
    throw new UsageError(`the config ${file} cannot be read`);
  }
  let parsed: unknown;
  try {
    parsed = JSON.parse(text);
  } catch (error) {
    throw new UsageError(`the config ${file} is not valid JSON: ${(error as Error).message}`);
  }
  const directory = dirname(resolve(file));
  return checkGradingConfig(parsed, directory, (mesh) => resolve(directory, mesh));
}

async function sceneGeometry(scene: GradingScene): Promise<BufferGeometry> {
  if (isPrimitiveName(scene.mesh)) return loadMesh(scene.mesh);
  let bytes: Buffer;
  try {
    bytes = readFileSync(scene.mesh);
  } catch {
    throw new UsageError(`scene "${scene.name}": the mesh file ${scene.mesh} cannot be read`);
  }
  try {
    return await loadMesh(new File([new Uint8Array(bytes)], basename(scene.mesh)));
  } catch (error) {
    throw new UsageError(`scene "${scene.name}": ${(error as Error).message}`);
  }
}

/** Grades the submissions against the reference; writes results.json, report.html, junit.xml, the pictures and each `--format`'s files; returns the results. */
export async function grade(options: GradeOptions): Promise<GradingResults> {
  const log = options.log ?? ((line: string) => console.log(line));
  const started = performance.now();
  const { config, models: ownModels } = await loadGradingConfig(options.config);
  const shard = parseShard(options.shard);
  const formats = parseFormats(options.formats ?? []);
  const jobs = options.jobs ?? 1;
  if (!Number.isInteger(jobs) || jobs < 1 || jobs > 16)
    throw new UsageError(`--jobs must be a whole number from 1 to 16, got ${jobs}`);
  const everyone = findSubmissionFolders(options.folders, config);
  // Over the whole class, before the shard is taken: each shard's files are named as in a run of the whole class.
  const names = outputNames(everyone.map((folder) => basename(folder)));
  const folders = shardOf(everyone, shard);
  for (const format of formats) {
    if (format.file && folders.length !== 1)
      throw new UsageError(
        `--format ${format.name}=${format.file} writes one submission's file, but ${folders.length} submissions are graded`,
      );
  }
  const out = resolve(options.out);
  mkdirSync(join(out, 'pictures'), { recursive: true });
  const geometries = await Promise.all(config.scenes.map(sceneGeometry));
  const catalogue = [...MISTAKE_CATALOGUE, ...(await loadCourseMistakes(config.mistakes)), ...modelMistakes(ownModels)];
  const meshFiles = config.scenes.map((s) => s.mesh).filter((m) => !isPrimitiveName(m));
  const standalone = fileURLToPath(new URL('./shading-viewports.standalone.js', import.meta.url));
  const count = Object.keys(config.models).length;
  const width = Math.ceil(Math.max(...config.scenes.map((s) => count * s.width + 2 * (count - 1)))) + 16;
  const height = Math.ceil(Math.max(...config.scenes.map((s) => s.height))) + 16;
  // Everything started from here on is closed on every path, the last started first.
  const started_: (() => Promise<void>)[] = [];
  let submissions: SubmissionResult[];
  try {
    const server = await startGradingServer(standalone, meshFiles);
    started_.push(() => server.close());
    const session = await startChromiumSession(
      {
        viewport: { width: Math.max(width, 800), height: Math.max(height, 600) },
        deviceScaleFactor: config.devicePixelRatio,
      },
      async (page) => {
        page.on('pageerror', (error) => log(`  page error: ${error.message}`));
        await openGradingPage(page, server.url, pageModels(ownModels));
      },
    );
    started_.push(() => session.close());
    const context: GradingContext = {
      config,
      references: createReferenceCache(config, geometries, out),
      catalogue,
      meshOf: (_i, scene) => (isPrimitiveName(scene.mesh) ? scene.mesh : server.meshUrl(scene.mesh)),
      out,
      outputNames: names,
    };
    log(
      `grading ${folders.length} submission${folders.length === 1 ? '' : 's'}${shard ? ` (shard ${shard.index}/${shard.count})` : ''} in ${session.executable}${jobs > 1 ? `, ${jobs} at once` : ''}`,
    );
    submissions = await gradeClass(folders, jobs, session, context, (result) =>
      log(summaryLines({ passed: result.passed, scenes: [], shard: null, submissions: [result] }, 0)[0] as string),
    );
  } catch (error) {
    if (error instanceof GraderFault)
      writeFaultOutputs(
        out,
        error,
        config,
        folders.map((f) => names.get(basename(f)) ?? basename(f)),
        formats,
      );
    throw error;
  } finally {
    for (const close of started_.reverse()) await close().catch(() => undefined);
  }
  const results: GradingResults = {
    passed: submissions.every((s) => s.passed),
    scenes: config.scenes.map((s, i) => ({
      name: s.name,
      mesh: isPrimitiveName(s.mesh) ? s.mesh : basename(s.mesh),
      width: s.width,
      height: s.height,
      hidden: s.hidden,
      points: Object.fromEntries(
        (Object.keys(config.models) as ShadingModel[]).map((model) => [model, scenePoints(config, i, model)]),
      ),
    })),
    shard: shard ? `${shard.index}/${shard.count}` : null,
    submissions,
  };
  writeOutputs(out, results);
  writeFormats(out, results, formats);
  const seconds = (performance.now() - started) / 1000;
  for (const line of summaryLines(results, seconds).slice(-1)) log(`${line}${jobs > 1 ? `, ${jobs} at once` : ''}`);
  for (const warning of notJudgedWarnings(results)) log(warning);
  return results;
}

/** results.json, junit.xml and report.html of `results` into `out` (whose pictures/ the results point at). */
export function writeOutputs(out: string, results: GradingResults): void {
  writeFileSync(join(out, 'results.json'), `${JSON.stringify(results, null, 2)}\n`);
  writeFileSync(join(out, 'junit.xml'), junitXml(results));
  writeFileSync(join(out, 'report.html'), reportHtml(results, out));
}
