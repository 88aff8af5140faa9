// Proves that one shader's endless loop stays with its model: a submission whose phong.frag.glsl loops forever, graded
// by the built CLI in Chromium, gets TIME_LIMIT for phong alone, in a sentence that names its files, while its flat and
// Gouraud programs are graded and pass with their points (each model graded again alone, in its own time budget,
// after the browser is restarted). It does not cover --jobs (robustClass.ts does, in the packed course folder).
import { spawnSync } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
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
