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
//
// The parts: run/setup.mjs (paths, options, plan, targets, results), run/server.mjs (the pages built and served),
// run/BenchPage.mjs, one module per measurement in run/measure/, run/report.mjs (the table).
// @ts-check
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { dirname, join } from 'node:path';
import { chromium } from 'playwright';
import { createServer, runnerImport } from 'vite';
import { BenchPage, pageFor } from './run/BenchPage.mjs';
import { measureDrag } from './run/measure/drag.mjs';
import { measureFigureHandoff } from './run/measure/figureHandoff.mjs';
import { measureHandoff } from './run/measure/handoff.mjs';
import { measureIdle } from './run/measure/idle.mjs';
import { measureParseInBrowser } from './run/measure/parseInBrowser.mjs';
import { measureParseInNode } from './run/measure/parseInNode.mjs';
import { measureProfiles } from './run/measure/profiles.mjs';
import { rendererString } from './run/measure/renderer.mjs';
import { measureSize } from './run/measure/size.mjs';
import { measureWall } from './run/measure/wall.mjs';
import { report } from './run/report.mjs';
import { ensureMillionFile, launchOptions, servePages } from './run/server.mjs';
import { DIST, PLAN, ROOT, log, options, results, started } from './run/setup.mjs';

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
        log(`idle: ${results.idle?.component} draws (component), ${results.idle?.baseline} (baseline)`);
        await measureDrag(pages);
        log(
          `drag: ${results.drag?.paced.componentTreeCommits} component-tree commits, ${results.drag?.paced.draws} draws (paced)`,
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
  // The results object is shared with every module: refilled in place with the earlier run's.
  const earlier = JSON.parse(readFileSync(options.report, 'utf8'));
  for (const key of Object.keys(results)) delete results[key];
  Object.assign(results, earlier, { checks: [] });
  report();
} else
  main().catch((error) => {
    console.error(error);
    process.exit(1);
  });
