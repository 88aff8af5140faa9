// Proves that a failed lab verdict says what the CLI says of the same picture: a Phong fragment shader that scales its
// colour to 60 % (no catalogued mistake) fails in the lab with the first limit it missed and describeDifference's
// sentence, the very sentence the grading CLI adds to that scene's failures in results.json, on a config's scene.
import { spawnSync } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { DEFAULT_LAB_STATE } from '../../packages/shading-viewports/src/lab/state/defaultLabState';
import type { LabState } from '../../packages/shading-viewports/src/lab/state/LabState';
import { encodeLabState } from '../../packages/shading-viewports/src/lab/handIn/share/labLink';
import { EMBED_URL, expect, test } from './support';

const SUBMISSIONS = 'tests/fixtures/submissions';
const MODELS = ['flat', 'gouraud', 'phong'] as const;

test('a failed verdict shows the first limit missed and the CLI’s describeDifference sentence', async ({ page }) => {
  test.setTimeout(300_000);
  const course = JSON.parse(readFileSync(join(SUBMISSIONS, 'grading.config.json'), 'utf8')) as { scenes: object[] };
  const config = { ...course, scenes: course.scenes.slice(0, 1) };
  const scene = (config.scenes[0] as { name: string }).name;
  const work = mkdtempSync(join(tmpdir(), 'lab-difference-'));
  const student = join(work, 'class', 'dim');
  cpSync(join(SUBMISSIONS, 'own-es300'), student, { recursive: true });
  const fragment = readFileSync(join(student, 'phong.frag.glsl'), 'utf8');
  const end = '  fragColor = vec4(clamp(color, 0.0, 1.0), 1.0);';
  expect(fragment).toContain(end);
  const dim = fragment.replace(end, '  fragColor = vec4(clamp(color, 0.0, 1.0) * 0.6, 1.0);');
  writeFileSync(join(student, 'phong.frag.glsl'), dim);
  writeFileSync(join(work, 'grading.json'), JSON.stringify(config));
  const graded = spawnSync(
    'node',
    [
      'packages/shading-viewports/dist/cli.js',
      'grade',
      join(work, 'class'),
      '--config',
      join(work, 'grading.json'),
      '--out',
      join(work, 'out'),
    ],
    { encoding: 'utf8' },
  );
  expect([0, 1], graded.stderr).toContain(graded.status);
  const results = JSON.parse(readFileSync(join(work, 'out', 'results.json'), 'utf8'));
  const cli = results.submissions[0].models.phong.scenes[0] as {
    passed: boolean;
    failures: string[];
    diagnosis: unknown;
  };
  expect([cli.passed, cli.diagnosis]).toEqual([false, null]);
  const sentence = cli.failures.at(-1)!;
  expect(sentence).not.toMatch(/is above|levels off/);

  await page.route('**/difference/config.json', (route) => route.fulfill({ json: config }));
  const read = (model: string, stage: string) => readFileSync(join(student, `${model}.${stage}.glsl`), 'utf8');
  const state = {
    ...structuredClone(DEFAULT_LAB_STATE),
    sources: Object.fromEntries(
      MODELS.map((m) => [m, { vertexShader: read(m, 'vert'), fragmentShader: read(m, 'frag') }]),
    ),
  } as LabState;
  await page.goto(
    `${EMBED_URL}/dist/lab.html?config=${encodeURIComponent('/difference/config.json')}#s=${await encodeLabState(state)}`,
  );
  const verdict = page.locator('[data-lab-model="phong"] [data-lab-verdict]');
  await expect(verdict).toHaveAttribute('data-lab-verdict', 'fail', { timeout: 90_000 });
  await expect(verdict).toHaveAttribute('data-lab-verdict-scene', scene);
  const numbers = page.locator('[data-lab-model="phong"] [data-lab-numbers]');
  // The first limit the CLI found missed, named once after the numbers (the line does not repeat its number).
  const first = cli.failures[0]!;
  const missed = /^mean error .* is above (\S+)$/.exec(first)?.[1];
  const off = /\(at most (.*) allowed\)$/.exec(first)?.[1];
  const limit = missed ? `missed: mean error above ${missed}` : `missed: more than ${off} off`;
  await expect(numbers).toContainText(`— ${limit}; ${sentence}`, { timeout: 60_000 });
});
