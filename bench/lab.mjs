// @ts-check
// The shader lab's speed (issue 19): from the last keystroke to the verdict of all three models, for the teapot at
// 300 × 300 CSS pixels, in dist/lab.html (the standalone lab, served as static files) with the suite's browser flags.
// Each round opens the lab on the course's correct programs, waits for their verdicts, then types a comment at the end
// of the flat, Gouraud and Phong fragment shaders in turn (a typist's 40 ms between keys), and times, for each model,
// its edit's last keystroke → its new verdict (compile delay, compile, draw, read-back, comparison; the reference
// frames are the scene's, drawn before); a round's figure is the slowest of the three. (Timing all three from the
// very last keystroke waited forever: moving to the next tab takes longer than the 300 ms compile delay, so the first
// models' verdicts come before the last key.) Also the page open → all three first verdicts.
// Usage: npm run build && node bench/lab.mjs [rounds]   (default 5; prints a table and a JSON line)
import { createReadStream, existsSync, readFileSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { runnerImport } from 'vite';
import { encodeLabState, defaultLabState } from 'shading-viewports/lab';
import { summary } from './lib/stats.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const dist = join(root, 'packages/shading-viewports/dist');
const rounds = Number(process.argv[2] ?? 5);
const MODELS = ['flat', 'gouraud', 'phong'];

const server = createServer((request, response) => {
  const path = new URL(request.url ?? '/', 'http://x').pathname;
  const file = path.startsWith('/dist/') ? join(dist, path.slice(6)) : '';
  if (!file || !existsSync(file) || !statSync(file).isFile()) return void response.writeHead(404).end();
  response.writeHead(200, {
    'Content-Type': file.endsWith('.js')
      ? 'text/javascript'
      : file.endsWith('.html')
        ? 'text/html'
        : 'application/octet-stream',
  });
  createReadStream(file).pipe(response);
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(undefined)));

const state = defaultLabState('course');
for (const model of MODELS) {
  const read = (stage) =>
    readFileSync(join(root, 'tests/fixtures/submissions/own-es300', `${model}.${stage}.glsl`), 'utf8');
  state.sources[model] = { vertexShader: read('vert'), fragmentShader: read('frag') };
}
const url = `http://127.0.0.1:${/** @type {import('node:net').AddressInfo} */ (server.address()).port}/dist/lab.html#s=${await encodeLabState(state)}`;

// The test suite's browser flags: the one list, in the package's source (read through Vite, as run.mjs reads playwright.config.ts).
const { CHROMIUM_ARGS } = (await runnerImport(join(root, 'packages/shading-viewports/src/cli/chromiumFlags.ts')))
  .module;
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: CHROMIUM_ARGS,
});
const first = [];
const edit = [];
for (let round = 0; round < rounds; round++) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  await page.addInitScript(() => {
    window.benchVerdicts = [];
    window.benchStart = performance.now();
    document.addEventListener('verdict', (event) =>
      window.benchVerdicts.push({
        model: /** @type {CustomEvent} */ (event).detail.model,
        passed: /** @type {CustomEvent} */ (event).detail.passed,
        at: performance.now(),
      }),
    );
    // The last keystroke of each model's edit (benchModel: the tab being typed in).
    window.benchLastKeys = {};
    document.addEventListener(
      'keydown',
      () => window.benchModel && (window.benchLastKeys[window.benchModel] = performance.now()),
      true,
    );
  });
  await page.goto(url);
  await page.waitForFunction((models) => models.every((m) => window.benchVerdicts.some((v) => v.model === m)), MODELS, {
    timeout: 120_000,
  });
  first.push(await page.evaluate(() => Math.max(...window.benchVerdicts.map((v) => v.at)) - window.benchStart));
  const before = await page.evaluate(() => window.benchVerdicts.length);
  for (const model of MODELS) {
    await page.locator(`[data-lab-tab="${model}.fragment"]`).click();
    await page.locator('[data-lab-editor] .cm-content').click();
    await page.keyboard.press('ControlOrMeta+End');
    await page.evaluate((model) => (window.benchModel = model), model);
    await page.keyboard.type('\n// checked', { delay: 40 });
    await page.evaluate(() => (window.benchModel = undefined));
  }
  await page
    .waitForFunction(
      ({ models, before }) =>
        models.every((m) =>
          window.benchVerdicts.slice(before).some((v) => v.model === m && v.at > window.benchLastKeys[m]),
        ),
      { models: MODELS, before },
      { timeout: 60_000 },
    )
    .catch(async (error) => {
      console.error(
        await page.evaluate(() => ({
          lastKeys: window.benchLastKeys,
          verdicts: window.benchVerdicts,
          statuses: [...document.querySelectorAll('[data-lab-status]')].map((e) => e.getAttribute('data-lab-status')),
          text: document.querySelector('[data-lab-editor] .cm-content')?.textContent?.slice(-200),
        })),
      );
      throw error;
    });
  const { latency, passed } = await page.evaluate(
    ({ models, before }) => {
      // Each model's first verdict after its own last keystroke (the waitForFunction above saw one for each).
      const last = models.map((m) => {
        const at = window.benchLastKeys[m];
        const verdict = window.benchVerdicts.slice(before).find((v) => v.model === m && v.at > at);
        return { delay: /** @type {{ at: number }} */ (verdict).at - at, passed: Boolean(verdict?.passed) };
      });
      return { latency: Math.max(...last.map((v) => v.delay)), passed: last.every((v) => v.passed) };
    },
    { models: MODELS, before },
  );
  if (!passed)
    throw new Error('the correct programs did not pass after the edit: the measurement would not be of a verdict');
  edit.push(latency);
  await page.close();
}
await browser.close();
server.close();

const row = (name, samples) => {
  const s = summary(samples);
  return `${name.padEnd(44)} median ${s.median.toFixed(0).padStart(5)} ms   min ${s.min.toFixed(0).padStart(5)}   max ${s.max.toFixed(0).padStart(5)}   (n = ${samples.length})`;
};
console.log('Shader lab, teapot, 3 models at 300 × 300 CSS px, Chromium + SwiftShader');
console.log(row("a model's last keystroke → its verdict (slowest)", edit));
console.log(row('page opened → all three first verdicts', first));
console.log(JSON.stringify({ lastKeystrokeToVerdicts: summary(edit), openToFirstVerdicts: summary(first) }));
