// @ts-check
// Prints the loading times of the paths added for real files (issue 14): in Node (bench/loadPathsBench.ts) and in
// Chromium (bench/pages/loadPaths.html, with the launch options of playwright.config.ts), where Draco is timed: the
// first load of a page (decoder fetched, compiled, worker started) and the loads after it.
//   npm run build && node bench/loadPaths.mjs           full run (a few minutes here)
//   node bench/loadPaths.mjs --quick                     smaller meshes, fewer runs (under a minute)
//   options: --out FILE (default node_modules/.cache/shading-viewports-bench/loadPaths.json), --no-build
import { copyFileSync, existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { chromium } from 'playwright';
import { build, createServer, preview, runnerImport } from 'vite';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const PAGES_CONFIG = join(ROOT, 'bench/pages/vite.config.ts');
const OUT_DIR = join(ROOT, 'node_modules/.cache/shading-viewports-bench');
const MILLION = join(ROOT, 'node_modules/.cache/shading-viewports-bench-data/sphere-1m-v1.json');
const { values: options } = parseArgs({
  options: {
    quick: { type: 'boolean', default: false },
    'no-build': { type: 'boolean', default: false },
    out: { type: 'string', default: join(OUT_DIR, 'loadPaths.json') },
  },
});
const log = (...parts) => console.error('[loadPaths]', ...parts);

/** The browser cases: a name and the fixture files of one mesh (several files are given as File[]). */
/** @type {[string, string[]][]} */
const BROWSER_CASES = [
  ['Draco GLB, Box_Draco.glb (real)', ['real/Box_Draco.glb']],
  [
    'Draco glTF as files, BoxMetaDraco (.gltf + .bin + 2 PNG, real)',
    [
      'real/BoxMetaDraco/BoxMetaDraco.gltf',
      'real/BoxMetaDraco/buffer0.bin',
      'real/BoxMetaDraco/Texture0_MeshFeatures.png',
      'real/BoxMetaDraco/Texture1_MeshFeatures.png',
    ],
  ],
  ['uncompressed GLB, Box.glb (the Draco file’s twin, real)', ['real/Box.glb']],
  ['meshopt GLB, pirate.glb (real)', ['real/pirate.glb']],
  ['PLY binary, texcoord per face, texturedknot.ply (real)', ['real/texturedknot.ply']],
];

async function launchOptions() {
  const { module } = await runnerImport(join(ROOT, 'playwright.config.ts'));
  const launch = module.default?.use?.launchOptions ?? {};
  return { executablePath: launch.executablePath, args: module.CHROMIUM_ARGS ?? launch.args, headless: true };
}

const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
const ms = (v) => `${v.toFixed(v < 10 ? 2 : 1)} ms`;

async function main() {
  /** @type {{ node: { [key: string]: any }[]; browser: { [key: string]: any }[] }} */
  const results = { node: [], browser: [] };
  // A dev server rather than runnerImport: loadMesh imports its parsers on first use.
  const server = await createServer({
    root: ROOT,
    configFile: false,
    logLevel: 'silent',
    appType: 'custom',
    server: { middlewareMode: true, ws: false },
  });
  try {
    const bench = await server.ssrLoadModule(join(ROOT, 'bench/loadPathsBench.ts'));
    log('Node');
    results.node = await bench.benchLoadPathsInNode(options.quick, existsSync(MILLION) ? MILLION : undefined);
  } finally {
    await server.close();
  }
  if (!existsSync(join(ROOT, 'packages/shading-viewports/dist/index.js')))
    throw new Error('packages/shading-viewports/dist is missing: run `npm run build` first');
  if (!options['no-build'] || !existsSync(join(OUT_DIR, 'loadPaths.html'))) {
    log('building the bench pages');
    await build({ configFile: PAGES_CONFIG, logLevel: 'warn' });
  }
  for (const [, files] of BROWSER_CASES) {
    for (const file of files) {
      mkdirSync(dirname(join(OUT_DIR, 'data', file)), { recursive: true });
      copyFileSync(join(ROOT, 'tests/fixtures', file), join(OUT_DIR, 'data', file));
    }
  }
  const pages = await preview({
    configFile: PAGES_CONFIG,
    logLevel: 'warn',
    preview: { host: '127.0.0.1', port: 5190, strictPort: false, open: false },
  });
  const base = /** @type {NonNullable<typeof pages.resolvedUrls>} */ (pages.resolvedUrls).local[0].replace(/\/$/, '');
  const browser = await chromium.launch(await launchOptions());
  try {
    log('Chromium');
    for (const [name, files] of BROWSER_CASES) {
      // A fresh context per case: nothing cached, so the first load pays for the decoder as a first visit does.
      const context = await browser.newContext();
      const page = await context.newPage();
      const errors = [];
      page.on('pageerror', (error) => errors.push(error.message));
      await page.goto(`${base}/loadPaths.html`);
      await page.waitForFunction(() => window.loadPathsBench !== undefined);
      const s = await page.evaluate(
        ([urls, rounds]) => window.loadPathsBench.run(urls, rounds),
        /** @type {[string[], number]} */ ([files.map((f) => `/data/${f}`), options.quick ? 3 : 15]),
      );
      await context.close();
      if (errors.length) throw new Error(`${name}: ${errors.join('; ')}`);
      results.browser.push({
        name,
        triangles: s.triangles,
        firstMs: s.first,
        warmMedianMs: median(s.warm),
        warm: s.warm,
      });
    }
  } finally {
    await browser.close();
    await new Promise((done) => pages.httpServer.close(done));
  }

  console.log('\nLoading paths of real files — Node (loadMesh of the bytes, median of the runs after one warm-up)');
  console.log(`${'file'.padEnd(92)} ${'size'.padStart(10)} ${'items'.padStart(9)}  median (min–max)`);
  for (const r of results.node) {
    console.log(
      `${r.name.padEnd(92)} ${`${(r.bytes / 1000).toFixed(1)} kB`.padStart(10)} ${String(r.items).padStart(9)}  ${ms(r.medianMs)} (${ms(r.minMs)}–${ms(r.maxMs)}), ${r.runs} runs`,
    );
  }
  console.log(
    '\nChromium (loadMesh by URL; several files as File[]): first load of a fresh page, then the median of the loads after it',
  );
  for (const r of results.browser)
    console.log(
      `${r.name.padEnd(92)} ${String(r.triangles).padStart(9)} tris  first ${ms(r.firstMs)}, then ${ms(r.warmMedianMs)}`,
    );
  mkdirSync(dirname(options.out), { recursive: true });
  writeFileSync(options.out, `${JSON.stringify(results, null, 2)}\n`);
  log(`wrote ${options.out}`);
}

main().catch((error) => {
  console.error(error);
  process.exit(1);
});
