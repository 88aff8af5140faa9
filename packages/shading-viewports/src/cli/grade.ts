import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { basename, dirname, join, posix, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { BufferGeometry } from 'three';
import type { ShadingModel } from '../models/shadingModels';
import { isPrimitiveName } from '../mesh/primitives/primitives';
import { loadMesh } from '../mesh/loadMesh';
import { renderReferenceFrame } from '../reference/renderReferenceFrame';
import type { ReferenceFrame, ReferenceOptions } from '../reference/referenceTypes';
import { compareWithReference } from '../testing/compareWithReference';
import { referenceMask } from '../testing/referenceMask';
import { differencePicture, encodePng } from './encodePng';
import { UsageError, checkGradingConfig, type GradingConfig, type GradingScene } from './gradingConfig';
import { captureScene, mountSubmission, openGradingPage } from './gradingPage';
import { junitXml, summaryLines, type GradingResults, type ModelResult, type SceneResult, type SubmissionResult } from './gradingResults';
import { startGradingServer } from './gradingServer';
import { launchChromium } from './launchChromium';
import { reportHtml } from './reportHtml';
import { findSubmissionFolders, parseShard, readSubmission, shardOf, type Submission } from './submissions';

/** What `shading-viewports grade` was asked to do. */
export interface GradeOptions {
  folders: string[];
  config: string;
  out: string;
  shard?: string;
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

const safe = (name: string) => name.replace(/[^A-Za-z0-9._-]+/g, '_');

/** Grades the submissions against the reference; writes results.json, report.html, junit.xml and the pictures; returns the results. */
export async function grade(options: GradeOptions): Promise<GradingResults> {
  const log = options.log ?? ((line: string) => console.log(line));
  const started = performance.now();
  const config = readGradingConfig(options.config);
  const shard = parseShard(options.shard);
  const folders = shardOf(findSubmissionFolders(options.folders, config), shard);
  const out = resolve(options.out);
  mkdirSync(join(out, 'pictures'), { recursive: true });
  const geometries = await Promise.all(config.scenes.map(sceneGeometry));
  const references = new Map<string, ReferenceFrame>();
  const referenceOf = (i: number, model: ShadingModel, width: number, height: number): { frame: ReferenceFrame; file: string } => {
    const key = `${i}-${model}-${width}x${height}`;
    const file = posix.join('pictures', 'reference', `${key}.png`);
    let frame = references.get(key);
    if (!frame) {
      const scene = config.scenes[i] as GradingScene;
      frame = renderReferenceFrame({ geometry: geometries[i] as BufferGeometry, model, width, height, ...sceneProps(scene) });
      references.set(key, frame);
      mkdirSync(join(out, 'pictures', 'reference'), { recursive: true });
      writeFileSync(join(out, file), encodePng(width, height, frame.pixels));
    }
    return { frame, file };
  };

  const meshFiles = config.scenes.map((s) => s.mesh).filter((m) => !isPrimitiveName(m));
  const standalone = fileURLToPath(new URL('./shading-viewports.standalone.js', import.meta.url));
  const server = await startGradingServer(standalone, meshFiles);
  const { browser, executable } = await launchChromium();
  const submissions: SubmissionResult[] = [];
  try {
    const count = Object.keys(config.models).length;
    const width = Math.ceil(Math.max(...config.scenes.map((s) => count * s.width + 2 * (count - 1)))) + 16;
    const height = Math.ceil(Math.max(...config.scenes.map((s) => s.height))) + 16;
    const context = await browser.newContext({ viewport: { width: Math.max(width, 800), height: Math.max(height, 600) }, deviceScaleFactor: config.devicePixelRatio });
    const page = await context.newPage();
    page.on('pageerror', (error) => log(`  page error: ${error.message}`));
    await openGradingPage(page, server.url);
    log(`grading ${folders.length} submission${folders.length === 1 ? '' : 's'}${shard ? ` (shard ${shard.index}/${shard.count})` : ''} in ${executable}`);
    for (const folder of folders) {
      const submission = readSubmission(folder, config);
      const result = await gradeSubmission(page, submission, config, (i, scene) => (isPrimitiveName(scene.mesh) ? scene.mesh : server.meshUrl(scene.mesh)), referenceOf, out);
      submissions.push(result);
      log(summaryLines({ passed: result.passed, scenes: [], shard: null, submissions: [result] }, 0)[0] as string);
    }
    await context.close();
  } finally {
    await browser.close();
    await server.close();
  }
  const results: GradingResults = {
    passed: submissions.every((s) => s.passed),
    scenes: config.scenes.map((s) => ({ name: s.name, mesh: isPrimitiveName(s.mesh) ? s.mesh : basename(s.mesh), width: s.width, height: s.height })),
    shard: shard ? `${shard.index}/${shard.count}` : null,
    submissions,
  };
  writeOutputs(out, results);
  for (const line of summaryLines(results, (performance.now() - started) / 1000).slice(-1)) log(line);
  return results;
}

/** results.json, junit.xml and report.html of `results` into `out` (whose pictures/ the results point at). */
export function writeOutputs(out: string, results: GradingResults): void {
  writeFileSync(join(out, 'results.json'), `${JSON.stringify(results, null, 2)}\n`);
  writeFileSync(join(out, 'junit.xml'), junitXml(results));
  writeFileSync(join(out, 'report.html'), reportHtml(results, out));
}

/** A scene's props for the reference (checked by the component's validation when the config was read). */
function sceneProps(scene: GradingScene): Pick<ReferenceOptions, 'light' | 'material' | 'rotation' | 'zoom' | 'scale' | 'normalMatrix' | 'background'> {
  const { light, material, rotation, zoom, scale, normalMatrix, background } = scene;
  return { light, material, rotation, zoom, scale, normalMatrix, background } as Pick<ReferenceOptions, 'light' | 'material' | 'rotation' | 'zoom' | 'scale' | 'normalMatrix' | 'background'>;
}

async function gradeSubmission(
  page: Parameters<typeof mountSubmission>[0],
  submission: Submission,
  config: GradingConfig,
  meshOf: (i: number, scene: GradingScene) => string,
  referenceOf: (i: number, model: ShadingModel, width: number, height: number) => { frame: ReferenceFrame; file: string },
  out: string,
): Promise<SubmissionResult> {
  const started = performance.now();
  const models: Record<string, ModelResult> = {};
  for (const model of Object.keys(config.models) as ShadingModel[]) {
    const error = submission.errors[model];
    models[model] = { passed: !error, error: error ?? null, scenes: [] };
  }
  const graded = (Object.keys(submission.programs) as ShadingModel[]).filter((m) => !submission.errors[m]);
  if (graded.length > 0) {
    await mountSubmission(page, graded, submission.programs, meshOf(0, config.scenes[0] as GradingScene));
    for (const [i, scene] of config.scenes.entries()) {
      const capture = await captureScene(page, graded, scene, meshOf(i, scene));
      for (const model of graded) {
        const result = models[model] as ModelResult;
        const shot = capture[model];
        if (!shot) continue;
        if ('error' in shot) {
          result.error ??= shot.error;
          result.passed = false;
          result.scenes.push({ name: scene.name, meanError: null, offFraction: null, worstError: null, compared: 0, passed: false, failures: [shot.error.message.split('\n')[0] ?? ''], width: 0, height: 0, pictures: null });
          continue;
        }
        const { pixels } = shot;
        const { frame, file } = referenceOf(i, model, pixels.width, pixels.height);
        const sameTriangle = model === 'flat';
        const comparison = compareWithReference(pixels, frame, { sameTriangle, ...config.tolerances });
        const base = posix.join('pictures', safe(submission.name), `${model}-${i + 1}`);
        mkdirSync(join(out, 'pictures', safe(submission.name)), { recursive: true });
        writeFileSync(join(out, `${base}.png`), encodePng(pixels.width, pixels.height, pixels.data));
        const mask = referenceMask(frame, { sameTriangle });
        writeFileSync(join(out, `${base}-difference.png`), encodePng(pixels.width, pixels.height, differencePicture(pixels.width, pixels.height, pixels.data, frame.pixels, mask, config.tolerances.tolerance)));
        const scenePassed = comparison.passed;
        result.passed &&= scenePassed;
        const sceneResult: SceneResult = {
          name: scene.name,
          meanError: comparison.meanError,
          offFraction: comparison.offFraction,
          worstError: comparison.worstError,
          compared: comparison.compared,
          passed: scenePassed,
          failures: comparison.failures,
          width: pixels.width,
          height: pixels.height,
          pictures: { submission: `${base}.png`, reference: file, difference: `${base}-difference.png` },
        };
        result.scenes.push(sceneResult);
      }
    }
  }
  const passed = Object.values(models).every((m) => m.passed);
  return { name: submission.name, passed, seconds: (performance.now() - started) / 1000, models };
}
