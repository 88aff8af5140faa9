// @ts-check
// Time to load and show a 1-million-triangle course-JSON file: from setting `mesh` on a <shading-viewports> element
// (the standalone build, served as static files) to `data-ready="true"` (all three canvases drew it). Download over
// loopback, parse in the worker, geometry, upload and first frame of three 400 px canvases are all included.
// Usage: npm run build && node bench/loadAndShow.mjs [rounds]   (uses the file bench/run.mjs generates and caches)
import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { runnerImport } from 'vite';

const root = fileURLToPath(new URL('..', import.meta.url));
const million = join(root, 'node_modules/.cache/shading-viewports-bench-data/sphere-1m-v1.json');
if (!existsSync(million))
  throw new Error(`${million} is missing: run \`node --expose-gc bench/run.mjs --quick\` once to generate it`);
const dist = join(root, 'packages/shading-viewports/dist');
const rounds = Number(process.argv[2] ?? 3);

const page = `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,">
<script type="module" src="/dist/shading-viewports.standalone.js"></script></head>
<body style="margin:0"><shading-viewports id="figure" controls="false" antialias="true" style="width:1204px"></shading-viewports></body></html>`;
const server = createServer((request, response) => {
  const path = new URL(request.url ?? '/', 'http://x').pathname;
  if (path === '/') return void response.writeHead(200, { 'Content-Type': 'text/html' }).end(page);
  const file = path === '/million.json' ? million : path.startsWith('/dist/') ? join(dist, path.slice(6)) : '';
  if (!file || !existsSync(file) || !statSync(file).isFile()) return void response.writeHead(404).end();
  response.writeHead(200, {
    'Content-Type': file.endsWith('.js') ? 'text/javascript' : 'application/json',
    'Content-Length': statSync(file).size,
  });
  createReadStream(file).pipe(response);
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(undefined)));
const url = `http://127.0.0.1:${/** @type {import('node:net').AddressInfo} */ (server.address()).port}/`;

// The test suite's browser flags: the one list, in the package's source (read through Vite, as run.mjs reads playwright.config.ts).
const { CHROMIUM_ARGS } = (await runnerImport(join(root, 'packages/shading-viewports/src/cli/chromiumFlags.ts')))
  .module;
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: CHROMIUM_ARGS,
});
const times = [];
for (let round = 0; round < rounds; round++) {
  const tab = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await tab.goto(url);
  await tab.waitForFunction(() => customElements.get('shading-viewports'));
  const ms = await tab.evaluate(
    () =>
      new Promise((resolve) => {
        const element = /** @type {HTMLElement} */ (document.getElementById('figure'));
        const start = performance.now();
        element.addEventListener('ready', () => resolve(performance.now() - start), { once: true });
        element.setAttribute('mesh', '/million.json');
      }),
  );
  times.push(ms);
  if (process.env.SHOT) await tab.screenshot({ path: process.env.SHOT });
  console.log(`round ${round + 1}: ${(ms / 1000).toFixed(2)} s from mesh attribute to all three canvases drawn`);
  await tab.close();
}
times.sort((a, b) => a - b);
console.log(
  `1M triangles, course JSON (${(statSync(million).size / 1e6).toFixed(0)} MB): median ${(times[Math.floor(times.length / 2)] / 1000).toFixed(2)} s, min ${(times[0] / 1000).toFixed(2)} s, max ${(times[times.length - 1] / 1000).toFixed(2)} s`,
);
await browser.close();
server.close();
