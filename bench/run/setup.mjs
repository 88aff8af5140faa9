// @ts-check
// The run's settings, shared by the server, the pages, the measurements and the report: the paths, the command-line
// options, the plan (how much of everything), the targets, the results being filled in and the log.
import { execFileSync } from 'node:child_process';
import { existsSync, statSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';

// Production builds of React for the pages: Vite's module runner (used to read TypeScript) would otherwise set
// NODE_ENV to "development", and the React plugin would then emit development JSX calls.
process.env.NODE_ENV = 'production';

export const ROOT = fileURLToPath(new URL('../..', import.meta.url));

export const PAGES_CONFIG = join(ROOT, 'bench/pages/vite.config.ts');

export const OUT_DIR = join(ROOT, 'node_modules/.cache/shading-viewports-bench');

export const DATA_CACHE = join(ROOT, 'node_modules/.cache/shading-viewports-bench-data');

export const PROFILE_DIR = join(ROOT, 'node_modules/.cache/shading-viewports-bench-profiles');

export const DIST = join(ROOT, 'packages/shading-viewports/dist');

export const TEAPOT = join(ROOT, 'packages/shading-viewports/src/mesh/primitives/teapot.json');

export const MILLION_FILE = 'sphere-1m-v1.json';

export const { values: options } = parseArgs({
  options: {
    quick: { type: 'boolean', default: false },
    profile: { type: 'boolean', default: false },
    out: { type: 'string', default: join(ROOT, 'bench/results.json') },
    port: { type: 'string', default: '5180' },
    'no-build': { type: 'boolean', default: false },
    report: { type: 'string' },
    // Only these mesh sizes for the frame, first-frame and memory figures, e.g. --triangles 10000 (while iterating).
    triangles: { type: 'string' },
  },
});

/** How much of everything: repeats sized so the full run stays under ~10 minutes at ~1.2–3 s per 1M frame. */
export const PLAN = options.quick
  ? {
      sizes: [{ triangles: 10_000, mounts: 2, frames: 6, warmFrames: 1 }],
      warmMount: false,
      idleMs: 3000,
      // 14 steps (was 20) to leave the quick run room for the hand-off and the wall, under a minute in all.
      dragSteps: 14,
      parse: [{ name: 'teapot', file: 'teapot.json', rounds: 5, perRound: 10 }],
      handoff: { triangles: 10_000, sizes: [398], frames: 6, sharedSize: 0 },
      figureHandoff: [{ triangles: 10_000, size: 398, frames: 5 }],
      wall: { triangles: 10_000, instances: 8, columns: 2, repeats: 1, timeoutMs: 20_000, stallMs: 2_000 },
    }
  : {
      sizes: [
        { triangles: 10_000, mounts: 6, frames: 60, warmFrames: 3 },
        { triangles: 100_000, mounts: 4, frames: 20, warmFrames: 2 },
        { triangles: 1_000_000, mounts: 3, frames: 8, warmFrames: 1 },
      ],
      warmMount: true,
      idleMs: 3000,
      dragSteps: 60,
      parse: [
        { name: 'teapot', file: 'teapot.json', rounds: 15, perRound: 20 },
        { name: '1M triangles', file: MILLION_FILE, rounds: 4, perRound: 1 },
      ],
      // The hand-off of one viewport's frame: sizes in device pixels, drawn into a shared WebGL canvas of the
      // viewport's size (0: as the component's is when its viewports have one size).
      handoff: { triangles: 10_000, sizes: [200, 398, 800], frames: 40, sharedSize: 0 },
      // The hand-off of a three-view figure's frame: a WebGL canvas per view, copies, transfers (figureHandoff.ts).
      figureHandoff: [
        { triangles: 10_000, size: 398, frames: 40 },
        { triangles: 100_000, size: 398, frames: 20 },
      ],
      // Eight figures on one 1920×1340 screen; a run stops after timeoutMs, or stallMs without a new draw or ready figure.
      wall: { triangles: 100_000, instances: 8, columns: 2, repeats: 2, timeoutMs: 120_000, stallMs: 15_000 },
    };

if (options.triangles) {
  const wanted = options.triangles.split(',').map(Number);
  PLAN.sizes = PLAN.sizes.filter((size) => wanted.includes(size.triangles));
}

export const TARGETS = {
  frameRatio: 1.05,
  propFrameRatio: 1.05,
  // By mesh size (triangles): 1.0 at 100k and 1M (the renderer issue's), 1.2 at 10k.
  firstFrameRatio: { 10000: 1.2, 100000: 1.0, 1000000: 1.0 },
  idleDraws: 0,
  dragCommits: 0,
  dragDrawsPerStep: 3,
  parseRatio: 1.5,
  geometriesPerMesh: 1,
  // The wall: every viewport drawn, and live GPU buffers at most 1.5 × one copy of the mesh per figure.
  wallViewportsDrawn: 'all',
  wallBufferRatio: 1.5,
};

/** The window of the wall page (eight figures on one screen), CSS pixels. */
export const WALL_WINDOW = { width: 1920, height: 1340 };

export function gitHead() {
  try {
    return execFileSync('git', ['rev-parse', '--short', 'HEAD'], { cwd: ROOT, encoding: 'utf8' }).trim();
  } catch {
    return null;
  }
}

export const started = Date.now();

/**
 * A measurement's figures as results.json keeps them, by name (mesh size, page, view…). Their shapes are the pages'
 * (bench/pages/src/benchTypes.ts) and the measurement modules'; the report reads them back from earlier files too, so
 * they are read loosely here.
 * @typedef {{ [name: string]: any }} Figures
 */

/**
 * Everything a run measured: each measurement module fills in its part, the report reads them all.
 * @typedef {object} BenchResults
 * @property {Figures} meta
 * @property {typeof TARGETS} targets
 * @property {Figures} frames
 * @property {Figures} propFrames
 * @property {Figures} firstFrame
 * @property {Figures} memory
 * @property {Figures} geometries
 * @property {Figures | null} idle
 * @property {Figures | null} drag
 * @property {Figures[] | null} handoff
 * @property {Figures[] | null} figureHandoff
 * @property {Figures | null} wall
 * @property {{ node: Figures[]; browser: Figures[] }} parse
 * @property {Figures | null} size
 * @property {Figures | null} profile
 * @property {string[]} pageErrors
 * @property {{ name: string; value: unknown; target: unknown; pass: boolean }[]} checks
 */

/** @type {BenchResults} */
export const results = {
  meta: {
    command: `node bench/run.mjs ${process.argv.slice(2).join(' ')}`.trim(),
    gitHead: gitHead(),
    distBuilt: existsSync(join(ROOT, 'packages/shading-viewports/dist/index.js'))
      ? statSync(join(ROOT, 'packages/shading-viewports/dist/index.js')).mtime.toISOString()
      : null,
    date: new Date().toISOString(),
    quick: options.quick,
    node: process.version,
    cpus: cpus().length,
    loadAverageStart: loadavg().map((l) => Math.round(l * 100) / 100),
  },
  targets: TARGETS,
  frames: {},
  propFrames: {},
  firstFrame: {},
  memory: {},
  geometries: {},
  idle: null,
  drag: null,
  handoff: null,
  figureHandoff: null,
  wall: null,
  parse: { node: [], browser: [] },
  size: null,
  profile: null,
  pageErrors: [],
  checks: [],
};

export const log = (...parts) =>
  console.error(`[bench ${((Date.now() - started) / 1000).toFixed(0).padStart(3)} s]`, ...parts);
