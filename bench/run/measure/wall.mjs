// @ts-check
// A wall of figures on one screen (wall.html): every viewport drawn, the GPU buffers they hold.
import { summary } from '../../lib/stats.mjs';
import { BenchPage } from '../BenchPage.mjs';
import { PLAN, TARGETS, WALL_WINDOW, log, results } from '../setup.mjs';

/**
 * Eight three-view figures on one 1920×1340 screen (bench/pages/src/wall.tsx), a fresh page each repeat: the time
 * from mount until all 24 viewports are ready and shaded, or how many were drawn when the run stopped.
 */
export async function measureWall(browser, base) {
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
