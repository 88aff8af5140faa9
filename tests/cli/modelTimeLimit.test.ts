// Proves that one shader's fault stays with its model: a submission whose phong.frag.glsl loops forever, graded by the
// built CLI in Chromium, gets TIME_LIMIT for phong alone, in a sentence that names its files, while its flat and
// Gouraud programs are graded and pass with their points (each model graded again alone, in its own time budget,
// after the browser is restarted). The same for a page that crashes whenever phong is drawn (a real renderer crash,
// made over a second DevTools connection with Page.crash while phong's viewport is on the page), with --jobs 1 and 2.
// It does not make a shader that crashes Chromium by itself (none is known on SwiftShader), and it does not cover a
// class with --jobs (robustClass.ts does, in the packed course folder).
import { spawn, spawnSync } from 'node:child_process';
import { chmodSync, cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import puppeteer, { type Browser } from 'puppeteer-core';
import { afterAll, expect, it } from 'vitest';
import type { GradingResults } from '../../packages/shading-viewports/src/cli/gradingResults';

const cli = fileURLToPath(new URL('../../packages/shading-viewports/dist/cli.js', import.meta.url));
const own = fileURLToPath(new URL('../fixtures/submissions/own-es300/', import.meta.url));
const fixtureConfig = fileURLToPath(new URL('../fixtures/submissions/grading.config.json', import.meta.url));
const LIMIT = 10;
const dir = mkdtempSync(join(tmpdir(), 'model-time-limit-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

it('a loop in phong.frag.glsl is TIME_LIMIT for phong only, naming the file; flat and Gouraud are graded', () => {
  const submission = join(dir, 'loops-in-phong');
  cpSync(own, submission, { recursive: true });
  const fragment = join(submission, 'phong.frag.glsl');
  const text = readFileSync(fragment, 'utf8');
  const end = '  fragColor = vec4(clamp(color, 0.0, 1.0), 1.0);';
  expect(text).toContain(end);
  // A loop the compiler cannot remove: its counter reaches the colour, its exit is never taken.
  writeFileSync(
    fragment,
    text.replace(
      end,
      `  float spin = 0.0;\n  while (uShininess > 0.0) { spin += 1.0; if (spin < -1.0 + sin(spin) * 0.0) break; }\n${end}\n  if (spin > 1e30) fragColor.r = 0.0;`,
    ),
  );
  const config = JSON.parse(readFileSync(fixtureConfig, 'utf8')) as { scenes: unknown[] };
  writeFileSync(
    join(dir, 'grading.json'),
    JSON.stringify({ ...config, scenes: config.scenes.slice(0, 1), timeLimit: LIMIT }),
  );
  const started = performance.now();
  const run = spawnSync(
    'node',
    [cli, 'grade', submission, '--config', join(dir, 'grading.json'), '--out', join(dir, 'out')],
    {
      encoding: 'utf8',
      timeout: 300_000,
    },
  );
  const seconds = (performance.now() - started) / 1000;
  console.log(run.stdout, `${seconds.toFixed(1)} s`);
  expect(run.status, run.stderr).toBe(1);
  const results = JSON.parse(readFileSync(join(dir, 'out', 'results.json'), 'utf8')) as GradingResults;
  const { models } = results.submissions[0]!;
  expect(models.phong!.error?.code).toBe('TIME_LIMIT');
  expect(models.phong!.error!.message).toBe(
    `phong (phong.vert.glsl, phong.frag.glsl) ran past the time limit of ${LIMIT} s alone (a shader that loops forever or runs too long); it is not graded, the other models are`,
  );
  expect(models.phong!.points).toBe(0);
  for (const model of ['flat', 'gouraud']) {
    expect(models[model]!.error, model).toBeNull();
    expect(models[model]!.passed, model).toBe(true);
    expect(models[model]!.points, model).toBe(1);
  }
  expect(run.stdout).toContain('FAIL loops-in-phong: flat pass, gouraud pass, phong TIME_LIMIT');
  // Once all together, once phong alone: each stopped at the limit, and the hung Chromium killed (up to 10 s each).
  expect(seconds).toBeLessThan(2 * LIMIT + 90);
}, 300_000);

/** A free TCP port on 127.0.0.1. */
function freePort(): Promise<number> {
  return new Promise((done) => {
    const server = createServer().listen(0, '127.0.0.1', () => {
      const { port } = server.address() as { port: number };
      server.close(() => done(port));
    });
  });
}

/**
 * Until `running()` is false: over DevTools at `port` (each Chromium the CLI starts there, restarts included), crashes
 * every page that shows a phong viewport. Resolves to the number of pages crashed.
 */
async function crashPhongPages(port: number, running: () => boolean): Promise<number> {
  let crashes = 0;
  let browser: Browser | undefined;
  while (running()) {
    try {
      if (!browser?.connected) browser = await puppeteer.connect({ browserURL: `http://127.0.0.1:${port}` });
      for (const target of browser.targets().filter((t) => t.type() === 'page')) {
        const cdp = await target.createCDPSession();
        const { result } = (await cdp.send('Runtime.evaluate', {
          expression: `!!document.querySelector('[data-shading="phong"]')`,
          returnByValue: true,
        })) as { result: { value?: boolean } };
        if (result.value) {
          crashes++;
          void cdp.send('Page.crash').catch(() => undefined); // answered by the crash, never by a reply
        } else await cdp.detach().catch(() => undefined);
      }
    } catch {
      // no browser on the port yet (starting, restarting) or a page gone meanwhile
      browser = undefined;
    }
    await new Promise((done) => setTimeout(done, 100));
  }
  await browser?.disconnect().catch(() => undefined);
  return crashes;
}

it.each([1, 2])(
  'a page that crashes while phong is drawn is TIME_LIMIT for phong only, naming its files; --jobs %i',
  async (jobs) => {
    const name = `crashes-in-phong-${jobs}`;
    const submission = join(dir, name);
    cpSync(own, submission, { recursive: true });
    const config = JSON.parse(readFileSync(fixtureConfig, 'utf8')) as { scenes: unknown[] };
    const configFile = join(dir, `grading-${name}.json`);
    writeFileSync(configFile, JSON.stringify({ ...config, scenes: config.scenes.slice(0, 1), timeLimit: 60 }));
    const port = await freePort();
    const stub = join(dir, `chromium-${name}`);
    writeFileSync(stub, `#!/bin/sh\nexec /usr/bin/chromium --remote-debugging-port=${port} "$@"\n`);
    chmodSync(stub, 0o755);
    const out = join(dir, `out-${name}`);
    const child = spawn(
      'node',
      [cli, 'grade', submission, '--config', configFile, '--out', out, '--jobs', String(jobs)],
      { env: { ...process.env, CHROMIUM_PATH: stub }, stdio: ['ignore', 'pipe', 'pipe'] },
    );
    let stdout = '';
    let stderr = '';
    child.stdout.on('data', (chunk: Buffer) => (stdout += chunk.toString()));
    child.stderr.on('data', (chunk: Buffer) => (stderr += chunk.toString()));
    let running = true;
    const exited = new Promise<number | null>((done) =>
      child.on('exit', (code) => {
        running = false;
        done(code);
      }),
    );
    const [code, crashes] = await Promise.all([exited, crashPhongPages(port, () => running)]);
    console.log(stdout);
    expect(code, stderr).toBe(1);
    // Once with the three models together, once phong alone.
    expect(crashes).toBeGreaterThanOrEqual(2);
    const results = JSON.parse(readFileSync(join(out, 'results.json'), 'utf8')) as GradingResults;
    const { models } = results.submissions[0]!;
    expect(models.phong!.error?.code).toBe('TIME_LIMIT');
    expect(models.phong!.error!.message).toMatch(
      /^phong \(phong\.vert\.glsl, phong\.frag\.glsl\) crashed the browser's page while it alone was drawn \(.*\); it is not graded, the other models are$/,
    );
    expect(models.phong!.points).toBe(0);
    for (const model of ['flat', 'gouraud']) {
      expect(models[model]!.error, model).toBeNull();
      expect(models[model]!.passed, model).toBe(true);
      expect(models[model]!.points, model).toBe(1);
    }
    expect(stdout).toContain(`FAIL ${name}: flat pass, gouraud pass, phong TIME_LIMIT`);
  },
  300_000,
);
