// Proves that a scene with too few pixels to judge costs no points in the built CLI, in Chromium: the torus at
// 300 × 300 (flat shading keeps 2874 pixels of the 3600 needed) and a teapot drawn small on purpose (zoom 0.3 in
// 200 × 200, too few in every model) are "not judged here" for a correct submission and for one with a wrong highlight alike, with all
// their points in results.json, Gradescope's, PrairieLearn's and GitHub Classroom's files; every format's maximum is
// still the config's total (30), and the run's output and report.html warn the teacher to give those scenes larger
// pictures. The judged scene (the teapot at 301 × 257) still fails the wrong highlight. The rule itself:
// tests/unit/grading/sceneVerdict.test.ts; the lab's side: tests/visual/labNotJudged.spec.ts.
import { spawnSync } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, expect, it } from 'vitest';
import type { GradingResults } from '../../packages/shading-viewports/src/cli/gradingResults';
import { reporterNotice, reporterTable, type ReporterRunner } from './systemSchemas';

const cli = fileURLToPath(new URL('../../packages/shading-viewports/dist/cli.js', import.meta.url));
const fixtures = fileURLToPath(new URL('../fixtures/submissions/', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'not-judged-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

const SCENES = [
  { name: 'torus, 300 x 300', mesh: 'torus', width: 300, height: 300 },
  { name: 'teapot drawn small, 200 x 200', mesh: 'teapot', width: 200, height: 200, zoom: 0.3 },
  { name: 'teapot, 301 x 257', mesh: 'teapot', width: 301, height: 257 },
];
/** Which scenes are not judged in each model (the masks counted in sceneVerdict.test.ts's way). */
const NOT_JUDGED: Record<string, number[]> = { flat: [0, 1], gouraud: [1], phong: [1] };

it('the torus and a small scene are not judged, with no points lost in any format, and the teacher is warned', () => {
  const config = JSON.parse(readFileSync(join(fixtures, 'grading.config.json'), 'utf8')) as object;
  writeFileSync(
    join(dir, 'grading.json'),
    JSON.stringify({ ...config, scenes: SCENES, points: { flat: 10, gouraud: 10, phong: 10 } }),
  );
  const class_ = join(dir, 'class');
  cpSync(join(fixtures, 'own-es300'), join(class_, 'right'), { recursive: true });
  cpSync(join(fixtures, 'own-es300-flipped-specular'), join(class_, 'wrong'), { recursive: true });
  const out = join(dir, 'out');
  const run = spawnSync(
    'node',
    [
      cli,
      'grade',
      class_,
      '--config',
      join(dir, 'grading.json'),
      '--out',
      out,
      '--format',
      'gradescope,prairielearn,github-classroom',
    ],
    { encoding: 'utf8', timeout: 400_000 },
  );
  console.log(run.stdout);
  const results = JSON.parse(readFileSync(join(out, 'results.json'), 'utf8')) as GradingResults;
  const byName = Object.fromEntries(results.submissions.map((s) => [s.name, s]));
  for (const name of ['right', 'wrong']) {
    for (const [model, result] of Object.entries(byName[name]!.models)) {
      expect(result.error, `${name} ${model}`).toBeNull();
      for (const [i, scene] of result.scenes.entries()) {
        const notJudged = NOT_JUDGED[model]!.includes(i);
        expect(scene.notJudged !== undefined, `${name} ${model} ${scene.name}`).toBe(notJudged);
        if (!notJudged) continue;
        expect(scene.notJudged).toMatch(/^not judged here: only \d+ of the \d+ pixels could be compared/);
        expect([scene.passed, scene.points, scene.failures, scene.diagnosis]).toEqual([true, 10 / 3, [], null]);
      }
    }
  }
  expect(byName.right!.score).toBeCloseTo(30, 9);
  // The wrong highlight still fails where it can be judged.
  expect(byName.wrong!.models.phong!.scenes[2]!.passed).toBe(false);

  for (const name of ['right', 'wrong']) {
    const gradescope = JSON.parse(readFileSync(join(out, 'gradescope', `${name}.json`), 'utf8')) as {
      score: number;
      tests: { name: string; score: number; max_score: number; status: string; output: string }[];
    };
    const prairie = JSON.parse(readFileSync(join(out, 'prairielearn', `${name}.json`), 'utf8')) as {
      score: number;
      tests: { name: string; points: number; max_points: number }[];
    };
    const classroom = JSON.parse(readFileSync(join(out, 'github-classroom', `${name}.json`), 'utf8')) as {
      results: Record<string, string>;
    };
    const runners = Object.values(classroom.results).map(
      (b) => JSON.parse(Buffer.from(b, 'base64').toString('utf8')) as ReporterRunner,
    );
    expect(
      gradescope.tests.reduce((sum, t) => sum + Math.round(100 * t.max_score), 0),
      name,
    ).toBe(3000);
    expect(
      prairie.tests.reduce((sum, t) => sum + Math.round(100 * t.max_points), 0),
      name,
    ).toBe(3000);
    expect(reporterNotice(runners).max).toBeCloseTo(30, 9);
    expect(reporterTable(runners).max).toBeCloseTo(30, 9);
    for (const [model, scenes] of Object.entries(NOT_JUDGED))
      for (const i of scenes) {
        const test = `${model}: ${SCENES[i]!.name}`;
        const g = gradescope.tests.find((t) => t.name === test)!;
        expect([g.status, g.score], `${name} ${test}`).toEqual(['passed', g.max_score]);
        expect(g.output).toContain(`${model}, ${SCENES[i]!.name}: not judged here`);
        const p = prairie.tests.find((t) => t.name === test)!;
        expect(p.points, `${name} ${test}`).toBe(p.max_points);
      }
    if (name === 'right') {
      expect(gradescope.score).toBeCloseTo(30, 9);
      expect(reporterNotice(runners).points).toBeCloseTo(30, 9);
    }
  }

  const warnings = run.stdout.split('\n').filter((line) => line.startsWith('warning: '));
  expect(warnings).toEqual([
    expect.stringMatching(
      /^warning: scene "torus, 300 x 300" \(300 × 300\) is not judged for flat: too few pixels can be compared with the reference \(flat 2874 of 90000 pixels\), .* Give this scene larger pictures in the config \(its width and height, or its zoom\)\.$/,
    ),
    expect.stringMatching(
      /^warning: scene "teapot drawn small, 200 x 200" \(200 × 200\) is not judged for flat, gouraud, phong: /,
    ),
  ]);
  const report = readFileSync(join(out, 'report.html'), 'utf8');
  for (const warning of warnings) expect(report).toContain(warning.replace(/"/g, '&quot;'));
  expect(report).toContain('<span class="pass">not judged</span>');
}, 420_000);
