// @ts-check
// Set-up: launch options from playwright.config.ts, the pages built and served (vite preview), the data files in place.
import { copyFileSync, existsSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { build, preview, runnerImport } from 'vite';
import { DATA_CACHE, DIST, MILLION_FILE, OUT_DIR, PAGES_CONFIG, PLAN, ROOT, TEAPOT, log, options } from './setup.mjs';

export async function launchOptions() {
  const { module } = await runnerImport(join(ROOT, 'playwright.config.ts'));
  const launch = module.default?.use?.launchOptions ?? {};
  const args = module.CHROMIUM_ARGS ?? launch.args;
  if (!Array.isArray(args)) throw new Error('playwright.config.ts exports no CHROMIUM_ARGS');
  return { executablePath: launch.executablePath, args, headless: true };
}

export async function servePages() {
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

export async function ensureMillionFile(parseModule) {
  if (!PLAN.parse.some((p) => p.file === MILLION_FILE)) return;
  const path = join(DATA_CACHE, MILLION_FILE);
  if (existsSync(path)) return;
  log('generating the 1M-triangle course-JSON file (once; cached in node_modules/.cache)');
  parseModule.writeMillionTriangleFile(path);
}
