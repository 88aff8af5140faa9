#!/usr/bin/env node
// The benchmark of issue 6: <ShadingViewports> against a bare three.js page drawing the same shaders, in Chromium
// with the Playwright suite's own launch options (flags and executable read from playwright.config.ts).
//
//   node --expose-gc bench/run.mjs            full run (10k, 100k, 1M triangles; about 8–12 minutes here)
//   node --expose-gc bench/run.mjs --quick    10k only, few repeats (the smoke test; well under a minute)
//   options: --out FILE (default bench/results.json), --profile (CPU profiles of frames and first frames),
//            --port N (first port tried, default 5180), --no-build (reuse the built pages),
//            --report FILE (print the table of an earlier results.json, measuring nothing)
//
// Besides the component against the baseline (frames, prop-change redraws, first frames, memory, idle, drag), it
// measures the hand-off of a frame to a visible 2D canvas (handoff.html) and a wall of eight figures (wall.html).
// Needs the package built (`npm run build`). Prints a table and writes the results as JSON. Every timing is a set of
// samples from pages measured alternately in the same run; a ratio is component median / baseline median.
import { execFileSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { basename, dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { chromium } from 'playwright';
import { build, createServer, preview, runnerImport } from 'vite';
import { summariseProfile } from './lib/profile.mjs';
import { summary } from './lib/stats.mjs';

// Production builds of React for the pages: Vite's module runner (used below to read TypeScript) would otherwise set
// NODE_ENV to "development", and the React plugin would then emit development JSX calls.
process.env.NODE_ENV = 'production';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const PAGES_CONFIG = join(ROOT, 'bench/pages/vite.config.ts');
const OUT_DIR = join(ROOT, 'node_modules/.cache/shading-viewports-bench');
const DATA_CACHE = join(ROOT, 'node_modules/.cache/shading-viewports-bench-data');
const PROFILE_DIR = join(ROOT, 'node_modules/.cache/shading-viewports-bench-profiles');
const DIST = join(ROOT, 'packages/shading-viewports/dist');
const TEAPOT = join(ROOT, 'packages/shading-viewports/src/mesh/primitives/teapot.json');
const MILLION_FILE = 'sphere-1m-v1.json';

const { values: options } = parseArgs({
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
const PLAN = options.quick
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

const TARGETS = {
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
const WALL_WINDOW = { width: 1920, height: 1340 };

/** The counted calls that draw: the read-back and the switches of a shared context left out (see measureFrames). */
function drawingCalls(counts) {
  const skipped = new Set(['readPixels', 'useProgram', 'bindVertexArray']);
  return Object.fromEntries(Object.entries(counts).filter(([name]) => !skipped.has(name)));
}

function gitHead() {
  try {
    return execFileSync('git', ['rev-parse', '--short', 'HEAD'], { cwd: ROOT, encoding: 'utf8' }).trim();
  } catch {
    return null;
  }
}

const started = Date.now();
let results = {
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

const log = (...parts) =>
  console.error(`[bench ${((Date.now() - started) / 1000).toFixed(0).padStart(3)} s]`, ...parts);

// ---------------------------------------------------------------------------------------------------------------
// Set-up: launch options from playwright.config.ts, the pages built and served, the data files in place.

async function launchOptions() {
  const { module } = await runnerImport(join(ROOT, 'playwright.config.ts'));
  const launch = module.default?.use?.launchOptions ?? {};
  const args = module.CHROMIUM_ARGS ?? launch.args;
  if (!Array.isArray(args)) throw new Error('playwright.config.ts exports no CHROMIUM_ARGS');
  return { executablePath: launch.executablePath, args, headless: true };
}

async function servePages() {
  if (!existsSync(join(DIST, 'index.js')))
    throw new Error('packages/shading-viewports/dist is missing: run `npm run build` first');
  if (!options['no-build'] || !existsSync(join(OUT_DIR, 'component.html'))) {
    log('building the bench pages');
    await build({ configFile: PAGES_CONFIG, logLevel: 'warn' });
  }
  mkdirSync(join(OUT_DIR, 'data'), { recursive: true });
  copyFileSync(TEAPOT, join(OUT_DIR, 'data/teapot.json'));
  if (PLAN.parse.some((p) => p.file === MILLION_FILE))
    copyFileSync(join(DATA_CACHE, MILLION_FILE), join(OUT_DIR, 'data', MILLION_FILE));
  const server = await preview({
    configFile: PAGES_CONFIG,
    logLevel: 'warn',
    preview: { host: '127.0.0.1', port: Number(options.port), strictPort: false, open: false },
  });
  const url = server.resolvedUrls?.local?.[0];
  if (!url) throw new Error('vite preview did not report a URL');
  return { server, base: url.replace(/\/$/, '') };
}

async function ensureMillionFile(parseModule) {
  if (!PLAN.parse.some((p) => p.file === MILLION_FILE)) return;
  const path = join(DATA_CACHE, MILLION_FILE);
  if (existsSync(path)) return;
  log('generating the 1M-triangle course-JSON file (once; cached in node_modules/.cache)');
  parseModule.writeMillionTriangleFile(path);
}

// ---------------------------------------------------------------------------------------------------------------
// Pages: one browser per page kind, so neither page is ever a background tab (background tabs get their animation
// frames throttled, which showed up as 1-second frames).

class BenchPage {
  constructor(kind, browser, base, viewport = { width: 1600, height: 900 }) {
    this.kind = kind;
    this.browser = browser;
    this.base = base;
    this.viewport = viewport;
    this.page = null;
    this.cdp = null;
  }

  async open(path) {
    if (!this.page) {
      const context = await this.browser.newContext({ viewport: this.viewport, deviceScaleFactor: 1 });
      this.page = await context.newPage();
      this.page.on('pageerror', (error) => results.pageErrors.push(`${this.kind}: ${error.message}`));
      this.page.on('console', (message) => {
        if (message.type() === 'error') results.pageErrors.push(`${this.kind}: console.error: ${message.text()}`);
      });
      this.cdp = await context.newCDPSession(this.page);
    }
    await this.page.goto(`${this.base}/${path}`);
    await this.page.waitForFunction(() =>
      ['bench', 'parseBench', 'handoffBench', 'wallBench'].some((name) => window[name] !== undefined),
    );
  }

  evaluate(fn, arg) {
    return this.page.evaluate(fn, arg);
  }

  async heap() {
    await this.cdp.send('HeapProfiler.collectGarbage');
    await this.cdp.send('HeapProfiler.collectGarbage');
    const usage = await this.cdp.send('Runtime.getHeapUsage');
    return {
      usedSize: usage.usedSize,
      backingStorageSize: usage.backingStorageSize ?? null,
      totalSize: usage.totalSize,
    };
  }

  async startProfile() {
    await this.cdp.send('Profiler.enable');
    await this.cdp.send('Profiler.setSamplingInterval', { interval: 250 });
    await this.cdp.send('Profiler.start');
  }

  async stopProfile(name) {
    const { profile } = await this.cdp.send('Profiler.stop');
    mkdirSync(PROFILE_DIR, { recursive: true });
    const file = join(PROFILE_DIR, `${name}.cpuprofile`);
    writeFileSync(file, JSON.stringify(profile));
    const fileOf = (url) => {
      const local = join(OUT_DIR, 'assets', basename(new URL(url, this.base).pathname));
      return url.startsWith(this.base) && existsSync(local) ? local : null;
    };
    return { file, ...summariseProfile(profile, fileOf, ROOT) };
  }
}

const pageFor = {
  component: 'component.html',
  baseline: 'baseline.html',
  componentNoPanel: 'component.html?controls=0',
};
/** The browser each page kind runs in (the panel-less component shares the component's). */
const browserOf = { component: 'component', baseline: 'baseline', componentNoPanel: 'component' };

// ---------------------------------------------------------------------------------------------------------------
// Measurements.

/** First frames (fresh page each, alternating which page goes first), then memory, geometries and frames. */
async function measureSize(pages, size) {
  const { triangles } = size;
  const key = String(triangles);
  const firstFrame = { component: [], baseline: [], componentNoPanel: [] };
  let last = {};
  for (let repeat = 0; repeat < size.mounts; repeat++) {
    // The panel-less variant first, so the component and baseline pages end mounted, ready for the frames.
    const order = ['componentNoPanel', ...(repeat % 2 === 0 ? ['component', 'baseline'] : ['baseline', 'component'])];
    for (const kind of order) {
      const page = pages[browserOf[kind]];
      const final = repeat === size.mounts - 1 && kind !== 'componentNoPanel';
      await page.open(pageFor[kind]);
      const mesh = await page.evaluate((n) => window.bench.makeMesh(n), triangles);
      const heapBefore = final ? await page.heap() : null;
      await page.evaluate(() => window.bench.resetCounters());
      const mount = await page.evaluate(() => window.bench.mount());
      firstFrame[kind].push(mount.ms);
      log(`${key} triangles: ${kind} first frame ${mount.ms.toFixed(0)} ms`);
      if (final) {
        const heapAfter = await page.heap();
        const counters = await page.evaluate(() => window.bench.counters());
        last[kind] = { mesh, mount, heapBefore, heapAfter, counters };
      }
    }
  }
  results.firstFrame[key] = {
    ...compare(firstFrame.component, firstFrame.baseline, TARGETS.firstFrameRatio[triangles] ?? 1.2),
    componentNoPanel: summary(firstFrame.componentNoPanel),
    samplesNoPanel: firstFrame.componentNoPanel,
  };
  results.memory[key] = Object.fromEntries(
    ['component', 'baseline'].map((kind) => {
      const { heapBefore, heapAfter, counters } = last[kind];
      return [
        kind,
        {
          jsHeapUsed: heapAfter.usedSize,
          jsHeapUsedByMount: heapAfter.usedSize - heapBefore.usedSize,
          backingStore: heapAfter.backingStorageSize,
          backingStoreByMount:
            heapAfter.backingStorageSize === null ? null : heapAfter.backingStorageSize - heapBefore.backingStorageSize,
          gpuBufferBytes: counters.webgl.bufferBytesLive,
          gpuBufferBytesUploaded: counters.webgl.bufferBytesUploaded,
          contexts: counters.webgl.contexts,
        },
      ];
    }),
  );
  results.geometries[key] = {
    mesh: last.component.mesh,
    component: last.component.counters.geometries,
    baseline: last.baseline.counters.geometries,
    canvases: { component: last.component.mount.canvases, baseline: last.baseline.mount.canvases },
    contextAttributes: {
      component: last.component.mount.contextAttributes,
      baseline: last.baseline.mount.contextAttributes,
    },
    sameContextAttributes:
      JSON.stringify(last.component.mount.contextAttributes) === JSON.stringify(last.baseline.mount.contextAttributes),
  };

  // Frames: both pages are mounted with the same mesh and turned the same number of steps, so their pixels agree.
  for (let i = 0; i < size.warmFrames; i++) {
    for (const kind of ['component', 'baseline']) await pages[kind].evaluate(() => window.bench.frame());
  }
  for (const kind of ['component', 'baseline']) await pages[kind].evaluate(() => window.bench.resetCounters());
  const frames = { component: [], baseline: [] };
  let pixelMismatches = 0;
  for (let i = 0; i < size.frames; i++) {
    const order = i % 2 === 0 ? ['component', 'baseline'] : ['baseline', 'component'];
    const pair = {};
    for (const kind of order) pair[kind] = await pages[kind].evaluate(() => window.bench.frame());
    for (const kind of order) frames[kind].push(pair[kind]);
    if (JSON.stringify(pair.component.pixels) !== JSON.stringify(pair.baseline.pixels)) pixelMismatches++;
  }
  const draws = {};
  for (const kind of ['component', 'baseline'])
    draws[kind] = (await pages[kind].evaluate(() => window.bench.counters())).webgl.draws;
  // Both pages must send the GPU the same drawing calls per frame (every WebGL2 method counted over two more frames):
  // all but the read-back (readPixels of WebGL canvases on the baseline, getImageData of 2D canvases on the component)
  // and the program and vertex-array switches of the component's one context, whose three views draw one geometry
  // with three programs where the baseline's three contexts keep one each bound.
  const census = {};
  for (const kind of ['component', 'baseline'])
    census[kind] = await pages[kind].evaluate(() => window.bench.glCensus(2));
  const ms = (kind) => frames[kind].map((f) => f.ms);
  results.frames[key] = {
    ...compare(ms('component'), ms('baseline'), TARGETS.frameRatio),
    waitForFrameMs: {
      component: summary(frames.component.map((f) => f.waitMs)),
      baseline: summary(frames.baseline.map((f) => f.waitMs)),
    },
    readBackMs: {
      component: summary(frames.component.map((f) => f.readMs)),
      baseline: summary(frames.baseline.map((f) => f.readMs)),
    },
    drawsPerFrame: { component: draws.component / size.frames, baseline: draws.baseline / size.frames },
    pixelMismatches,
    glCallsPer2Frames: census,
    sameGlCalls: JSON.stringify(drawingCalls(census.component)) === JSON.stringify(drawingCalls(census.baseline)),
  };
  log(
    `${key} triangles: frame median ${results.frames[key].component.median.toFixed(1)} vs ${results.frames[key].baseline.median.toFixed(1)} ms`,
  );
  await measurePropFrames(pages, size);
}

/**
 * Redraws after a prop change, as a user sees them: the component's root rendered again with a new `light` prop, the
 * baseline's uniform written and its three canvases drawn in the same task; both timed to `data-ready` and the
 * read-back of every canvas. Both pages get the same light positions in the same order, so their pixels agree.
 */
async function measurePropFrames(pages, size) {
  const key = String(size.triangles);
  let step = 0;
  for (let i = 0; i < size.warmFrames; i++, step++) {
    for (const kind of ['component', 'baseline']) await pages[kind].evaluate((s) => window.bench.propFrame(s), step);
  }
  for (const kind of ['component', 'baseline']) await pages[kind].evaluate(() => window.bench.resetCounters());
  const frames = { component: [], baseline: [] };
  let pixelMismatches = 0;
  for (let i = 0; i < size.frames; i++, step++) {
    const order = i % 2 === 0 ? ['component', 'baseline'] : ['baseline', 'component'];
    const pair = {};
    for (const kind of order) pair[kind] = await pages[kind].evaluate((s) => window.bench.propFrame(s), step);
    for (const kind of order) frames[kind].push(pair[kind]);
    if (JSON.stringify(pair.component.pixels) !== JSON.stringify(pair.baseline.pixels)) pixelMismatches++;
  }
  const draws = {};
  for (const kind of ['component', 'baseline'])
    draws[kind] = (await pages[kind].evaluate(() => window.bench.counters())).webgl.draws;
  const ms = (kind) => frames[kind].map((f) => f.ms);
  results.propFrames[key] = {
    prop: 'light',
    ...compare(ms('component'), ms('baseline'), TARGETS.propFrameRatio),
    waitForFrameMs: {
      component: summary(frames.component.map((f) => f.waitMs)),
      baseline: summary(frames.baseline.map((f) => f.waitMs)),
    },
    readBackMs: {
      component: summary(frames.component.map((f) => f.readMs)),
      baseline: summary(frames.baseline.map((f) => f.readMs)),
    },
    drawsPerFrame: { component: draws.component / size.frames, baseline: draws.baseline / size.frames },
    pixelMismatches,
  };
  log(
    `${key} triangles: prop-change redraw median ${results.propFrames[key].component.median.toFixed(1)} vs ${results.propFrames[key].baseline.median.toFixed(1)} ms`,
  );
}

/** Ratio of medians (the figure with the target), and the median of pairwise ratios (robust to slow drift). */
function compare(component, baseline, target) {
  const c = summary(component);
  const b = summary(baseline);
  const ratio = c.median / b.median;
  const pairs = component.slice(0, baseline.length).map((v, i) => v / baseline[i]);
  return {
    component: c,
    baseline: b,
    ratio,
    pairedRatio: summary(pairs),
    target,
    pass: ratio <= target,
    samples: { component, baseline },
  };
}

/**
 * The hand-off of a frame to a visible 2D canvas, per viewport (bench/pages/src/handoff.ts): render + drawImage +
 * read-back of the 2D canvas against render + read-back of the shared WebGL canvas, and against a WebGL canvas of the
 * viewport's own; medians over many frames.
 */
async function measureHandoff(page) {
  await page.open('handoff.html');
  const samples = await page.evaluate((o) => window.handoffBench.run(o), PLAN.handoff);
  results.handoff = samples.map((s) => {
    const own = summary(s.own);
    const shared = summary(s.shared);
    const handoff = summary(s.handoff);
    return {
      size: s.size,
      sharedSize: s.sharedSize,
      triangles: PLAN.handoff.triangles,
      own,
      shared,
      handoff,
      costPerViewportMs: handoff.median - shared.median,
      ratio: handoff.median / shared.median,
      ratioToOwnCanvas: handoff.median / own.median,
      pixelMismatches: s.pixelMismatches,
      samples: { own: s.own, shared: s.shared, handoff: s.handoff },
    };
  });
  for (const h of results.handoff)
    log(
      `hand-off ${h.size} px: ${h.handoff.median.toFixed(1)} vs ${h.shared.median.toFixed(1)} ms (own canvas ${h.own.median.toFixed(1)})`,
    );
}

/**
 * The hand-off of a three-view figure's frame (bench/pages/src/figureHandoff.ts): a WebGL canvas per view (as the
 * baseline), one context copying into 2D canvases, one OffscreenCanvas transferring its frames; medians of blocks.
 */
async function measureFigureHandoff(page) {
  await page.open('handoff.html');
  results.figureHandoff = [];
  for (const plan of PLAN.figureHandoff) {
    const s = await page.evaluate((o) => window.figureHandoffBench.run(o), plan);
    const own = summary(s.samples.own);
    const copy = summary(s.samples.copy);
    const transfer = summary(s.samples.transfer);
    results.figureHandoff.push({
      triangles: s.triangles,
      size: s.size,
      own,
      copy,
      transfer,
      copyRatio: copy.median / own.median,
      transferRatio: transfer.median / own.median,
      pixelMismatches: s.pixelMismatches,
      samples: s.samples,
    });
    log(
      `figure hand-off ${s.triangles} triangles, ${s.size} px: own ${own.median.toFixed(1)}, copy ${copy.median.toFixed(1)}, transfer ${transfer.median.toFixed(1)} ms`,
    );
  }
}

/**
 * Eight three-view figures on one 1920×1340 screen (bench/pages/src/wall.tsx), a fresh page each repeat: the time
 * from mount until all 24 viewports are ready and shaded, or how many were drawn when the run stopped.
 */
async function measureWall(browser, base) {
  const { repeats, ...options } = PLAN.wall;
  const runs = [];
  for (let repeat = 0; repeat < repeats; repeat++) {
    const page = new BenchPage('wall', browser, base, WALL_WINDOW);
    await page.open('wall.html');
    await page.evaluate((n) => window.wallBench.makeMesh(n), options.triangles);
    const run = await page.evaluate((o) => window.wallBench.run(o), options);
    runs.push(run);
    log(
      `wall: ${run.viewportsDrawn} of ${run.viewports} viewports drawn, ${run.instancesReady} of ${run.instances} figures ready (${run.stopped} after ${run.elapsedMs.toFixed(0)} ms), ${run.contextsCreated} contexts`,
    );
    await page.page.context().close();
  }
  const last = runs[runs.length - 1];
  const expected = options.instances * 3;
  const times = runs.map((r) => r.allReadyMs).filter((ms) => ms !== null);
  const bufferRatio = last.gpuBufferBytesLive / (options.instances * last.meshBytes);
  results.wall = {
    window: WALL_WINDOW,
    ...options,
    expectedViewports: expected,
    allReadyMs: times.length === runs.length ? summary(times) : null,
    viewportsDrawn: Math.min(...runs.map((r) => r.viewportsDrawn)),
    instancesReady: Math.min(...runs.map((r) => r.instancesReady)),
    contextsCreated: last.contextsCreated,
    contextsLost: last.contextsLost,
    gpuBufferBytesLive: last.gpuBufferBytesLive,
    meshBytes: last.meshBytes,
    bufferRatio,
    targets: { viewportsDrawn: expected, bufferRatio: TARGETS.wallBufferRatio },
    passDrawn: runs.every((r) => r.viewportsDrawn === expected && r.allReadyMs !== null),
    passBuffers: bufferRatio <= TARGETS.wallBufferRatio,
    runs,
  };
}

async function measureIdle(pages) {
  const [component, baseline] = await Promise.all(
    ['component', 'baseline'].map((kind) => pages[kind].evaluate((ms) => window.bench.idle(ms), PLAN.idleMs)),
  );
  results.idle = {
    ms: PLAN.idleMs,
    component,
    baseline,
    target: TARGETS.idleDraws,
    pass: component <= TARGETS.idleDraws,
  };
}

/** The light-x slider drag, on the profiling page (React's profiling build, so <Profiler onRender> runs). */
async function measureDrag(pages) {
  const page = pages.component;
  await page.open('profiling.html');
  await page.evaluate(() => window.bench.makeMesh(10_000));
  await page.evaluate(() => window.bench.mount());
  // The panel mounts once the first picture is on screen.
  await page.page.waitForFunction(() =>
    [...document.querySelectorAll('label')].some((l) => l.textContent?.trim() === 'light x'),
  );
  const slider = await page.evaluate(() => {
    const label = [...document.querySelectorAll('label')].find((l) => l.textContent?.trim() === 'light x');
    const input = label && document.getElementById(label.htmlFor);
    const track = input?.parentElement?.previousElementSibling;
    if (!(input instanceof HTMLInputElement) || !track) return null;
    const r = track.getBoundingClientRect();
    return { left: r.left, width: r.width, y: r.top + r.height / 2, value: input.value, id: input.id };
  });
  if (!slider) throw new Error("the panel's 'light x' slider was not found");
  const mouse = page.page.mouse;
  const value = () => page.evaluate((id) => document.getElementById(id).value, slider.id);

  const drag = async (paced) => {
    const startX = slider.left + slider.width * 0.15;
    const stepX = (slider.width * 0.7) / PLAN.dragSteps;
    await mouse.move(startX, slider.y);
    let ready = (await page.evaluate(() => window.bench.counters())).readyCount;
    await mouse.down();
    ready = await page.evaluate(([n]) => window.bench.waitReadyCount(n, 15_000).catch(() => n), [ready]);
    await page.evaluate(() => window.bench.resetCounters());
    const commitsBefore = (await page.evaluate(() => window.bench.commits())).length;
    const valueBefore = await value();
    let stalled = 0;
    const t0 = Date.now();
    for (let step = 1; step <= PLAN.dragSteps; step++) {
      await mouse.move(startX + step * stepX, slider.y);
      if (paced) {
        const next = await page.evaluate(([n]) => window.bench.waitReadyCount(n, 5_000).catch(() => -1), [ready]);
        if (next < 0) stalled++;
        else ready = next;
        // A step that brings no frame within 5 s means the slider no longer reaches the canvases: stop, and say so.
        if (stalled >= 3 && stalled === step) break;
      }
    }
    await mouse.up();
    // Let any frame still asked for land, then a little more: extra frames would show up here.
    await page.evaluate(() => new Promise((done) => setTimeout(done, 200)));
    await page.page.waitForFunction(
      () => document.querySelector('[data-shading-viewports]')?.getAttribute('data-ready') === 'true',
    );
    await page.evaluate(() => new Promise((done) => setTimeout(done, 500)));
    const wallMs = Date.now() - t0;
    const counters = await page.evaluate(() => window.bench.counters());
    const commits = (await page.evaluate(() => window.bench.commits())).slice(commitsBefore);
    const dom = commits.filter((c) => c.renderer === 1);
    const componentCommits = dom.filter((c) => c.other.length > 0);
    const names = {};
    for (const c of componentCommits) for (const n of c.other) names[n] = (names[n] ?? 0) + 1;
    return {
      paced,
      steps: PLAN.dragSteps,
      stalledSteps: stalled,
      wallMs,
      valueBefore,
      valueAfter: await value(),
      draws: counters.webgl.draws,
      drawsPerStep: counters.webgl.draws / PLAN.dragSteps,
      profilerCommits: counters.profilerCommits,
      reactDomCommits: dom.length,
      componentTreeCommits: componentCommits.length,
      panelOnlyCommits: dom.length - componentCommits.length,
      canvasRendererCommits: commits.length - dom.length,
      componentTreeRendered: names,
    };
  };
  const paced = await drag(true);
  const fast = await drag(false);
  results.drag = {
    paced,
    fast,
    targets: { componentTreeCommits: TARGETS.dragCommits, drawsPerStep: TARGETS.dragDrawsPerStep },
    pass:
      paced.componentTreeCommits <= TARGETS.dragCommits &&
      fast.componentTreeCommits <= TARGETS.dragCommits &&
      paced.drawsPerStep <= TARGETS.dragDrawsPerStep &&
      fast.drawsPerStep <= TARGETS.dragDrawsPerStep,
  };
}

async function measureParseInBrowser(page) {
  for (const worker of [true, false]) {
    await page.open(worker ? 'parse.html' : 'parse.html?worker=0');
    for (const item of PLAN.parse) {
      const s = await page.evaluate(
        ([url, rounds, perRound]) => window.parseBench.run(url, rounds, perRound),
        [`/data/${item.file}`, item.rounds, item.perRound],
      );
      const j = summary(s.jsonParse);
      const l = summary(s.loadMeshBytes);
      const name = worker ? item.name : `${item.name}, Worker unavailable`;
      results.parse.browser.push({
        name,
        worker,
        bytes: s.bytes,
        jsonParse: j,
        loadMeshBytes: l,
        ratio: l.median / j.median,
        target: TARGETS.parseRatio,
        pass: l.median / j.median <= TARGETS.parseRatio,
        geometriesPerLoad: s.geometriesPerLoad,
      });
      log(`browser parse ${name}: loadMesh ${l.median.toFixed(1)} ms vs JSON.parse ${j.median.toFixed(1)} ms`);
    }
  }
}

async function measureParseInNode(parseModule) {
  for (const item of PLAN.parse) {
    const path = item.file === MILLION_FILE ? join(DATA_CACHE, MILLION_FILE) : TEAPOT;
    const s = await parseModule.benchParseFile(item.name, path, item.rounds, item.perRound);
    const j = summary(s.jsonParse);
    const p = summary(s.parseCourseMesh);
    const l = summary(s.loadMeshBytes);
    results.parse.node.push({
      name: item.name,
      bytes: s.bytes,
      triangles: s.triangles,
      jsonParse: j,
      parseCourseMesh: p,
      loadMeshBytes: l,
      ratioParseCourseMesh: p.median / j.median,
      ratioLoadMesh: l.median / j.median,
      target: TARGETS.parseRatio,
      pass: p.median / j.median <= TARGETS.parseRatio && l.median / j.median <= TARGETS.parseRatio,
      geometriesPerLoad: s.geometriesPerLoad,
    });
    log(
      `node parse ${item.name}: parseCourseMesh ${p.median.toFixed(1)} / loadMesh ${l.median.toFixed(1)} vs JSON.parse ${j.median.toFixed(1)} ms`,
    );
  }
}

async function measureProfiles(pages) {
  const triangles = 10_000;
  const out = {};
  for (const kind of ['component', 'baseline']) {
    const page = pages[kind];
    await page.open(pageFor[kind]);
    await page.evaluate((n) => window.bench.makeMesh(n), triangles);
    await page.startProfile();
    await page.evaluate(() => window.bench.mount());
    out[`${kind}FirstFrame`] = await page.stopProfile(`${kind}-first-frame-10k`);
    for (let i = 0; i < 3; i++) await page.evaluate(() => window.bench.frame());
    await page.startProfile();
    for (let i = 0; i < 20; i++) await page.evaluate(() => window.bench.frame());
    out[`${kind}Frames`] = await page.stopProfile(`${kind}-20-frames-10k`);
  }
  // The course-JSON load of the teapot, many times over, against JSON.parse alone.
  const page = pages.baseline;
  await page.open('parse.html');
  await page.startProfile();
  await page.evaluate(() => window.parseBench.run('/data/teapot.json', 20, 20));
  out.parseTeapot = await page.stopProfile('parse-teapot-browser');
  results.profile = out;
}

async function rendererString(browser) {
  const page = await browser.newPage();
  const name = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    const info = gl?.getExtension('WEBGL_debug_renderer_info');
    const text = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl?.getParameter(gl.RENDERER);
    gl?.getExtension('WEBGL_lose_context')?.loseContext();
    return text;
  });
  await page.close();
  return name;
}

// ---------------------------------------------------------------------------------------------------------------
// Report.

const fmt = (v, digits = 1) => (v === null || v === undefined || Number.isNaN(v) ? '–' : Number(v).toFixed(digits));
const spread = (s) => `${fmt(s.min)} / ${fmt(s.median)} / ${fmt(s.p95)} / ${fmt(s.max)}`;
const kB = (bytes) => (bytes === null ? '–' : `${(bytes / 1000).toFixed(1)} kB`);
const MB = (bytes) => (bytes === null ? '–' : `${(bytes / 1e6).toFixed(1)} MB`);
const label = (n) => (Number(n) >= 1e6 ? `${Number(n) / 1e6}M` : `${Number(n) / 1e3}k`);

function check(name, value, target, pass) {
  results.checks.push({ name, value, target, pass });
}

function report() {
  const rows = [];
  const row = (metric, component, baseline, ratio, target, pass) =>
    rows.push([metric, component, baseline, ratio, target, pass === undefined ? '' : pass ? 'pass' : 'FAIL']);
  for (const [n, f] of Object.entries(results.frames)) {
    row(
      `frame ${label(n)} ms (min/med/p95/max, n=${f.component.n})`,
      spread(f.component),
      spread(f.baseline),
      fmt(f.ratio, 3),
      `≤ ${f.target}`,
      f.pass,
    );
    row(
      `  paired ratios min/med/max; ratio of minima`,
      `${fmt(f.pairedRatio.min, 2)} / ${fmt(f.pairedRatio.median, 3)} / ${fmt(f.pairedRatio.max, 2)}`,
      '',
      fmt(f.component.min / f.baseline.min, 3),
      '',
      undefined,
    );
    check(`frame time ratio ${label(n)}`, f.ratio, `≤ ${f.target}`, f.pass);
    row(
      `  of which wait for rAF (median)`,
      fmt(f.waitForFrameMs.component.median),
      fmt(f.waitForFrameMs.baseline.median),
      '',
      '',
      undefined,
    );
    row(
      `  of which read-back/GPU (median)`,
      fmt(f.readBackMs.component.median),
      fmt(f.readBackMs.baseline.median),
      '',
      '',
      undefined,
    );
    row(
      `  draws per frame; pixel mismatches`,
      `${fmt(f.drawsPerFrame.component, 2)}`,
      `${fmt(f.drawsPerFrame.baseline, 2)}`,
      `${f.pixelMismatches} of ${f.component.n}`,
      '3; 0',
      f.drawsPerFrame.component <= 3 && f.pixelMismatches === 0,
    );
    if (f.glCallsPer2Frames) {
      const calls = (c) =>
        Object.entries(c)
          .map(([k, v]) => `${k} ${v}`)
          .join(', ');
      row(
        `  WebGL calls in 2 frames (drawing calls the same on both pages: ${f.sameGlCalls})`,
        calls(f.glCallsPer2Frames.component),
        f.sameGlCalls ? 'same' : calls(f.glCallsPer2Frames.baseline),
        '',
        'same',
        f.sameGlCalls,
      );
      check(`same WebGL calls per frame ${label(n)}`, f.sameGlCalls, 'true', f.sameGlCalls);
    }
  }
  for (const [n, f] of Object.entries(results.propFrames ?? {})) {
    row(
      `redraw after a prop change (${f.prop}) ${label(n)} ms (min/med/p95/max, n=${f.component.n})`,
      spread(f.component),
      spread(f.baseline),
      fmt(f.ratio, 3),
      `≤ ${f.target}`,
      f.pass,
    );
    row(
      `  paired ratios min/med/max; ratio of minima`,
      `${fmt(f.pairedRatio.min, 2)} / ${fmt(f.pairedRatio.median, 3)} / ${fmt(f.pairedRatio.max, 2)}`,
      '',
      fmt(f.component.min / f.baseline.min, 3),
      '',
      undefined,
    );
    row(
      `  of which wait for rAF (median); read-back/GPU (median)`,
      `${fmt(f.waitForFrameMs.component.median)}; ${fmt(f.readBackMs.component.median)}`,
      `${fmt(f.waitForFrameMs.baseline.median)}; ${fmt(f.readBackMs.baseline.median)}`,
      '',
      '',
      undefined,
    );
    row(
      `  draws per redraw; pixel mismatches`,
      fmt(f.drawsPerFrame.component, 2),
      fmt(f.drawsPerFrame.baseline, 2),
      `${f.pixelMismatches} of ${f.component.n}`,
      '3; 0',
      f.drawsPerFrame.component <= 3 && f.pixelMismatches === 0,
    );
    check(`prop-change redraw ratio ${label(n)}`, f.ratio, `≤ ${f.target}`, f.pass);
  }
  for (const [n, f] of Object.entries(results.firstFrame)) {
    row(
      `first frame ${label(n)} ms (min/med/p95/max, n=${f.component.n})`,
      spread(f.component),
      spread(f.baseline),
      fmt(f.ratio, 3),
      `≤ ${f.target}`,
      f.pass,
    );
    row(
      `  component with controls={false} (no panel)`,
      spread(f.componentNoPanel),
      '',
      fmt(f.componentNoPanel.median / f.baseline.median, 3),
      '',
      undefined,
    );
    row(
      `  paired ratios min/med/max; ratio of minima`,
      `${fmt(f.pairedRatio.min, 2)} / ${fmt(f.pairedRatio.median, 3)} / ${fmt(f.pairedRatio.max, 2)}`,
      '',
      fmt(f.component.min / f.baseline.min, 3),
      '',
      undefined,
    );
    check(`first frame ratio ${label(n)}`, f.ratio, `≤ ${f.target}`, f.pass);
  }
  if (results.idle) {
    row(
      `idle draws in ${results.idle.ms / 1000} s`,
      String(results.idle.component),
      String(results.idle.baseline),
      '',
      `${results.idle.target}`,
      results.idle.pass,
    );
    check('idle draws', results.idle.component, `${results.idle.target}`, results.idle.pass);
  }
  if (results.drag) {
    for (const d of [results.drag.paced, results.drag.fast]) {
      const what = d.paced ? 'paced (waits for each frame)' : 'fast (no waiting)';
      const passCommits = d.componentTreeCommits <= TARGETS.dragCommits;
      const passDraws = d.drawsPerStep <= TARGETS.dragDrawsPerStep;
      row(
        `drag ${d.steps} steps ${what}: component-tree commits`,
        String(d.componentTreeCommits),
        '',
        '',
        `${TARGETS.dragCommits}`,
        passCommits,
      );
      row(
        `  Profiler onRender calls / panel-only commits / r3f commits`,
        `${d.profilerCommits} / ${d.panelOnlyCommits} / ${d.canvasRendererCommits}`,
        '',
        '',
        '',
        undefined,
      );
      row(
        `  draws (per step); stalled steps`,
        `${d.draws} (${fmt(d.drawsPerStep, 2)}); ${d.stalledSteps}`,
        '',
        '',
        `≤ ${TARGETS.dragDrawsPerStep}/step`,
        passDraws,
      );
      check(
        `drag ${d.paced ? 'paced' : 'fast'} component-tree commits`,
        d.componentTreeCommits,
        `${TARGETS.dragCommits}`,
        passCommits,
      );
      check(
        `drag ${d.paced ? 'paced' : 'fast'} draws per step`,
        d.drawsPerStep,
        `≤ ${TARGETS.dragDrawsPerStep}`,
        passDraws,
      );
    }
  }
  for (const h of results.handoff ?? []) {
    row(
      `hand-off ${h.size}×${h.size} px (in a ${h.sharedSize}² shared canvas): render+drawImage+read-back vs render+read-back ms`,
      spread(h.handoff),
      spread(h.shared),
      fmt(h.ratio, 3),
      '',
      undefined,
    );
    row(
      `  per viewport: hand-off cost (difference of medians); vs a WebGL canvas of its own`,
      `${fmt(h.costPerViewportMs, 2)} ms`,
      spread(h.own),
      fmt(h.ratioToOwnCanvas, 3),
      '',
      undefined,
    );
    row(
      `  pixel mismatches between the three variants`,
      `${h.pixelMismatches} of ${h.handoff.n}`,
      '',
      '',
      '0',
      h.pixelMismatches === 0,
    );
  }
  for (const f of results.figureHandoff ?? []) {
    row(
      `figure hand-off ${f.triangles / 1000}k, 3 views of ${f.size} px: one context copying (drawImage) vs a WebGL canvas per view ms`,
      spread(f.copy),
      spread(f.own),
      fmt(f.copyRatio, 3),
      '',
      undefined,
    );
    row(
      `  one OffscreenCanvas transferring its frames (transferToImageBitmap) vs a WebGL canvas per view`,
      spread(f.transfer),
      spread(f.own),
      fmt(f.transferRatio, 3),
      '',
      undefined,
    );
    row(
      `  blocks whose last pixels differed between the variants`,
      String(f.pixelMismatches),
      '',
      '',
      '0',
      f.pixelMismatches === 0,
    );
  }
  if (results.wall) {
    const w = results.wall;
    const runs = w.runs
      .map((r) =>
        r.allReadyMs === null
          ? `${r.viewportsDrawn} of ${r.viewports} drawn, ${r.instancesReady} ready (${r.stopped} at ${fmt(r.elapsedMs / 1000)} s)`
          : `${fmt(r.allReadyMs, 0)}`,
      )
      .join('; ');
    row(
      `wall: ${w.instances} figures, ${w.window.width}×${w.window.height}, ${label(w.triangles)}: mount to all ${w.expectedViewports} viewports ready and shaded ms`,
      w.allReadyMs ? spread(w.allReadyMs) : 'not all drawn',
      '',
      '',
      `${w.expectedViewports} of ${w.expectedViewports}`,
      w.passDrawn,
    );
    row(`  each run`, runs, '', '', '', undefined);
    row(
      `  WebGL contexts created (lost); viewport CSS px (canvas px)`,
      `${w.contextsCreated} (${w.contextsLost}); ${fmt(w.runs[0].viewportCssWidth)} (${w.runs[0].canvasWidth})`,
      '',
      '',
      '',
      undefined,
    );
    row(
      `  GPU buffer bytes live vs one copy of the mesh per figure`,
      MB(w.gpuBufferBytesLive),
      `${w.instances} × ${MB(w.meshBytes)}`,
      fmt(w.bufferRatio, 3),
      `≤ ${w.targets.bufferRatio}`,
      w.passBuffers,
    );
    check('wall viewports drawn', w.viewportsDrawn, `${w.expectedViewports}`, w.passDrawn);
    check('wall GPU buffer ratio', w.bufferRatio, `≤ ${w.targets.bufferRatio}`, w.passBuffers);
  }
  for (const p of results.parse.node) {
    row(`parse (Node) ${p.name}: JSON.parse ms`, '', spread(p.jsonParse), '', '', undefined);
    row(
      `  parseCourseMesh(JSON.parse) ms`,
      spread(p.parseCourseMesh),
      '',
      fmt(p.ratioParseCourseMesh, 3),
      `≤ ${p.target}`,
      p.ratioParseCourseMesh <= p.target,
    );
    row(
      `  loadMesh(bytes) ms; geometries per load`,
      `${spread(p.loadMeshBytes)}; ${p.geometriesPerLoad}`,
      '',
      fmt(p.ratioLoadMesh, 3),
      `≤ ${p.target}; 1`,
      p.ratioLoadMesh <= p.target && p.geometriesPerLoad === 1,
    );
    check(
      `parse Node ${p.name} parseCourseMesh ratio`,
      p.ratioParseCourseMesh,
      `≤ ${p.target}`,
      p.ratioParseCourseMesh <= p.target,
    );
    check(`parse Node ${p.name} loadMesh ratio`, p.ratioLoadMesh, `≤ ${p.target}`, p.ratioLoadMesh <= p.target);
  }
  for (const p of results.parse.browser) {
    row(
      `parse (browser) ${p.name}: loadMesh(bytes) vs JSON.parse ms`,
      spread(p.loadMeshBytes),
      spread(p.jsonParse),
      fmt(p.ratio, 3),
      `≤ ${p.target}`,
      p.pass,
    );
    if (p.worker !== false) check(`parse browser ${p.name} loadMesh ratio`, p.ratio, `≤ ${p.target}`, p.pass);
  }
  for (const [n, g] of Object.entries(results.geometries)) {
    const pass = g.component.rendered === TARGETS.geometriesPerMesh;
    row(
      `context attributes equal (antialias ${g.contextAttributes.component?.antialias}, alpha ${g.contextAttributes.component?.alpha})`,
      String(g.sameContextAttributes),
      '',
      '',
      'true',
      g.sameContextAttributes,
    );
    check(`same context attributes ${label(n)}`, g.sameContextAttributes, 'true', g.sameContextAttributes);
    row(
      `CPU geometries ${label(n)}: drawn by the 3 canvases (created)`,
      `${g.component.rendered} (${g.component.createdLarge} large)`,
      `${g.baseline.rendered} (${g.baseline.createdLarge} large)`,
      '',
      '1',
      pass,
    );
    check(`geometries drawn ${label(n)}`, g.component.rendered, '1', pass);
  }
  for (const [n, m] of Object.entries(results.memory)) {
    const c = m.component;
    const b = m.baseline;
    row(
      `memory ${label(n)}: JS heap after mount (added by mount)`,
      `${MB(c.jsHeapUsed)} (${MB(c.jsHeapUsedByMount)})`,
      `${MB(b.jsHeapUsed)} (${MB(b.jsHeapUsedByMount)})`,
      fmt(c.jsHeapUsed / b.jsHeapUsed, 2),
      '',
      undefined,
    );
    row(
      `  array buffers (added by mount)`,
      `${MB(c.backingStore)} (${MB(c.backingStoreByMount)})`,
      `${MB(b.backingStore)} (${MB(b.backingStoreByMount)})`,
      c.backingStore && b.backingStore ? fmt(c.backingStore / b.backingStore, 2) : '',
      '',
      undefined,
    );
    row(
      `  GPU buffer bytes (live, 3 contexts)`,
      MB(c.gpuBufferBytes),
      MB(b.gpuBufferBytes),
      fmt(c.gpuBufferBytes / b.gpuBufferBytes, 3),
      '',
      undefined,
    );
  }
  if (results.size) {
    const s = results.size;
    const upFront = s.upFrontGzip ?? s.packageGzip;
    row(
      `size: gzip the main entry loads up front (entry + static imports; peers excluded)`,
      kB(upFront),
      '',
      '',
      `≤ ${kB(s.budgets.package)}`,
      upFront <= s.budgets.package,
    );
    if (s.firstMeshGzip) {
      row(
        `  with what the first picture of a BufferGeometry needs`,
        kB(s.firstMeshGzip.geometry),
        '',
        '',
        '',
        undefined,
      );
      row(
        `  with what the first picture of mesh="teapot" needs (its data excluded)`,
        kB(s.firstMeshGzip.teapot),
        '',
        '',
        '',
        undefined,
      );
    }
    row(
      `  everything the entry can load (every format, worker, export; teapot data excluded)`,
      kB(s.packageGzip),
      '',
      '',
      '',
      undefined,
    );
    for (const f of s.files)
      row(
        `  ${f.file}${f.loaded ? ` (${f.loaded})` : ''}${f.counted ? '' : ` (not counted: ${f.note})`}`,
        kB(f.gzip),
        '',
        '',
        '',
        undefined,
      );
    for (const o of s.others ?? [])
      row(
        `  other entry ${o.subpath} (${o.file}, with its chunks; not in the budget)`,
        kB(o.gzip),
        '',
        '',
        '',
        undefined,
      );
    row(
      `size: standalone element bundle gzip`,
      s.standaloneGzip === null ? 'not built yet' : kB(s.standaloneGzip),
      '',
      '',
      `≤ ${kB(s.budgets.standalone)}`,
      s.standaloneGzip === null ? undefined : s.standaloneGzip <= s.budgets.standalone,
    );
    check('size dist gzip up front', upFront, `≤ ${s.budgets.package}`, upFront <= s.budgets.package);
    if (s.standaloneGzip !== null)
      check(
        'size standalone gzip',
        s.standaloneGzip,
        `≤ ${s.budgets.standalone}`,
        s.standaloneGzip <= s.budgets.standalone,
      );
  }
  const header = ['metric', 'component', 'baseline', 'ratio', 'target', ''];
  const widths = header.map((h, i) => Math.max(h.length, ...rows.map((r) => String(r[i]).length)));
  const line = (r) => r.map((c, i) => String(c).padEnd(widths[i])).join(' | ');
  console.log(`\n${results.meta.command} — ${results.meta.renderer}`);
  console.log(
    `load average ${results.meta.loadAverageStart.join(' ')} → ${results.meta.loadAverageEnd.join(' ')} on ${results.meta.cpus} cores; ${results.meta.durationS} s\n`,
  );
  console.log(line(header));
  console.log(widths.map((w) => '-'.repeat(w)).join('-|-'));
  for (const r of rows) console.log(line(r));
  if (results.profile) {
    for (const [name, p] of Object.entries(results.profile)) {
      console.log(`\nprofile ${name} (${p.totalMs} ms sampled; ${p.file})`);
      for (const m of p.modules.slice(0, 8)) console.log(`  ${fmt(m.ms).padStart(8)} ms  ${m.what}`);
      console.log('  top functions (self time):');
      for (const f of p.functions.slice(0, 12)) console.log(`  ${fmt(f.ms).padStart(8)} ms  ${f.what}`);
    }
  }
  if (results.pageErrors.length > 0) console.log(`\npage errors:\n  ${results.pageErrors.join('\n  ')}`);
  const failed = results.checks.filter((c) => !c.pass);
  console.log(
    `\n${results.checks.length - failed.length} of ${results.checks.length} targets met${failed.length ? `; not met: ${failed.map((c) => c.name).join(', ')}` : ''}`,
  );
}

// ---------------------------------------------------------------------------------------------------------------

async function main() {
  const launch = await launchOptions();
  // A dev server rather than runnerImport: loadMesh imports its parsers on first use, after runnerImport has closed.
  const nodeModules = await createServer({
    root: ROOT,
    configFile: false,
    logLevel: 'silent',
    appType: 'custom',
    server: { middlewareMode: true, ws: false },
  });
  const parseModule = await nodeModules.ssrLoadModule(join(ROOT, 'bench/parseBench.ts'));
  const { module: sizeModule } = await runnerImport(join(ROOT, 'bench/distSizes.ts'));
  await ensureMillionFile(parseModule);
  const { server, base } = await servePages();
  const browsers = { component: await chromium.launch(launch), baseline: await chromium.launch(launch) };
  try {
    results.meta.browser = `${browsers.component.version()} (${launch.executablePath ?? "Playwright's own"})`;
    results.meta.args = launch.args;
    results.meta.renderer = await rendererString(browsers.component);
    log(results.meta.renderer);
    const pages = {
      component: new BenchPage('component', browsers.component, base),
      baseline: new BenchPage('baseline', browsers.baseline, base),
    };

    if (PLAN.warmMount) {
      // One discarded first frame per page: compiles the shaders once (the GPU process caches programs for the run).
      for (const kind of ['component', 'baseline']) {
        await pages[kind].open(pageFor[kind]);
        await pages[kind].evaluate(() => window.bench.makeMesh(10_000));
        await pages[kind].evaluate(() => window.bench.mount());
      }
    }
    for (const size of PLAN.sizes) {
      await measureSize(pages, size);
      if (size.triangles === 10_000) {
        await measureIdle(pages);
        log(`idle: ${results.idle.component} draws (component), ${results.idle.baseline} (baseline)`);
        await measureDrag(pages);
        log(
          `drag: ${results.drag.paced.componentTreeCommits} component-tree commits, ${results.drag.paced.draws} draws (paced)`,
        );
      }
    }
    await measureHandoff(pages.baseline);
    await measureFigureHandoff(pages.baseline);
    await measureWall(browsers.component, base);
    await measureParseInBrowser(pages.baseline);
    if (options.profile) await measureProfiles(pages);
  } finally {
    await Promise.all(Object.values(browsers).map((b) => b.close()));
    await new Promise((done) => server.httpServer.close(done));
  }
  await measureParseInNode(parseModule);
  await nodeModules.close();
  const sizes = sizeModule.measureDist(DIST);
  results.size = { ...sizes, budgets: sizeModule.SIZE_BUDGETS, tolerance: sizeModule.SIZE_TOLERANCE };
  results.meta.loadAverageEnd = loadavg().map((l) => Math.round(l * 100) / 100);
  results.meta.durationS = Math.round((Date.now() - started) / 1000);
  report();
  mkdirSync(dirname(options.out), { recursive: true });
  writeFileSync(options.out, `${JSON.stringify(results, null, 2)}\n`);
  log(`wrote ${options.out}`);
}

if (options.report) {
  results = JSON.parse(readFileSync(options.report, 'utf8'));
  results.checks = [];
  report();
} else
  main().catch((error) => {
    console.error(error);
    process.exit(1);
  });
