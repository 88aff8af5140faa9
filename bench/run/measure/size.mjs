// @ts-check
// One mesh size: first frames, memory, geometries and frames, the component against the baseline.
import { summary } from '../../lib/stats.mjs';
import { browserOf, pageFor } from '../BenchPage.mjs';
import { TARGETS, log, results } from '../setup.mjs';
import { compare, measurePropFrames } from './propFrames.mjs';

/** The counted calls that draw: the read-back and the switches of a shared context left out (see measureFrames). */
export function drawingCalls(counts) {
  const skipped = new Set(['readPixels', 'useProgram', 'bindVertexArray']);
  return Object.fromEntries(Object.entries(counts).filter(([name]) => !skipped.has(name)));
}

/** First frames (fresh page each, alternating which page goes first), then memory, geometries and frames. */
export async function measureSize(pages, size) {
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
  /** @type {Record<'component' | 'baseline', { ms: number; waitMs: number; readMs: number }[]>} */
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
