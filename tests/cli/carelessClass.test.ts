// Proves, by grading tests/fixtures/careless-class with the built CLI (dist/cli.js) in Chromium and every --format,
// that no student gets marks for a source they did not write (empty, whitespace and comment-only files are
// EMPTY_SOURCE), that two names in Chinese letters only get files of their own, that a macOS zip's top folder, a
// left-over zip, a sub-folder and a wrong-case name are each graded as docs/grading.md says or named with what was
// found, that every format's maximum is the config's total with one score (GitHub Classroom's by its reporter's
// arithmetic), and that the hidden scene is named in no student's file, on error paths too. It needs `npm run build`;
// the package as installed from its tarball is courseFolder.test.ts's.
import { spawnSync } from 'node:child_process';
import { cpSync, existsSync, mkdtempSync, readFileSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { GradingResults } from '../../packages/shading-viewports/src/cli/gradingResults';
import {
  githubClassroomProblems,
  gradescopeProblems,
  prairieLearnProblems,
  reporterNotice,
  reporterTable,
} from './systemSchemas';
import type { ReporterRunner } from './systemSchemas';

const cliFile = fileURLToPath(new URL('../../packages/shading-viewports/dist/cli.js', import.meta.url));
const klass = fileURLToPath(new URL('../fixtures/careless-class/', import.meta.url));
const config = join(klass, 'grading.config.json');
let out = '';
let run: { status: number | null; stdout: string; stderr: string };
let results: GradingResults;

function grade(...args: string[]) {
  return spawnSync(process.execPath, [cliFile, 'grade', ...args], { encoding: 'utf8', timeout: 540_000 });
}
const read = (file: string) => readFileSync(join(out, file), 'utf8');
type Gradescope = {
  score: number;
  output: string;
  tests: { name: string; score: number; max_score: number; status: string; output: string; visibility: string }[];
};
const gradescope = (name: string) => JSON.parse(read(`gradescope/${name}.json`)) as Gradescope;
const prairie = (name: string) =>
  JSON.parse(read(`prairielearn/${name}.json`)) as { score: number; message: string; tests: { max_points: number }[] };
const classroom = (name: string) => {
  const file = JSON.parse(read(`github-classroom/${name}.json`)) as {
    runners: string;
    results: Record<string, string>;
  };
  return file.runners.split(',').map((runner) => {
    const base64 = file.results[runner] as string;
    expect(githubClassroomProblems(base64), runner).toEqual([]);
    return JSON.parse(Buffer.from(base64, 'base64').toString('utf8')) as ReporterRunner;
  });
};

beforeAll(() => {
  out = mkdtempSync(join(tmpdir(), 'careless-class-'));
  run = grade(klass, '--config', config, '--out', out, '--format', 'gradescope,prairielearn,github-classroom');
  console.log(run.stdout, run.stderr);
  results = JSON.parse(read('results.json')) as GradingResults;
}, 600_000);
afterAll(() => rmSync(out, { recursive: true, force: true }));

describe('a careless class, graded with every format', () => {
  it('grades every student, each under a name of their own', () => {
    expect(run.status).toBe(1);
    const names = results.submissions.map((s) => s.name);
    expect(names).toEqual([
      'comments-only',
      'empty-files',
      'left-over-zip',
      'mac-zip',
      'sub-folder',
      'whitespace-phong',
      'wrong-case',
      '李明',
      '王芳',
    ]);
    const files = results.submissions.map((s) => s.outputName);
    expect(new Set(files).size).toBe(files.length);
    const li = results.submissions.find((s) => s.name === '李明')!;
    const wang = results.submissions.find((s) => s.name === '王芳')!;
    expect([li.outputName, wang.outputName]).toEqual(['李明', '王芳']);
    expect([li.passed, wang.passed]).toEqual([true, false]);
    // Each one's pictures and files are its own: 李明's score in 李明's file, 王芳's in 王芳's.
    expect(readdirSync(join(out, 'pictures'))).toEqual(expect.arrayContaining(['李明', '王芳']));
    expect(li.models.phong!.scenes[0]!.pictures!.submission).toBe('pictures/李明/phong-1.png');
    expect(gradescope('李明').score).toBe(10);
    expect(gradescope('王芳').score).toBeLessThan(10);
    const html = read('report.html');
    expect(html).toContain('李明: <span class="pass">pass</span>, 10 of 10 points');
    expect(html).toMatch(/王芳: <span class="fail">fail<\/span>, [\d.]+ of 10 points/);
  });

  it('gives no marks for a source nobody wrote, and names the file', () => {
    const byName = Object.fromEntries(results.submissions.map((s) => [s.name, s]));
    const empty = byName['empty-files']!;
    expect(Object.values(empty.models).map((m) => m.error?.code)).toEqual([
      'EMPTY_SOURCE',
      'EMPTY_SOURCE',
      'EMPTY_SOURCE',
    ]);
    expect(empty.models.flat!.error!.message).toBe(
      'empty-files/flat.vert.glsl is empty, and empty-files/flat.frag.glsl is empty: the flat model earns no points',
    );
    expect([
      gradescope('empty-files').score,
      prairie('empty-files').score,
      reporterNotice(classroom('empty-files')).points,
    ]).toEqual([0, 0, 0]);
    const blank = byName['whitespace-phong']!;
    expect(blank.models.phong!.error!.message).toBe(
      'whitespace-phong/phong.frag.glsl holds only whitespace: the phong model earns no points',
    );
    expect([blank.models.flat!.passed, blank.models.gouraud!.passed]).toEqual([true, true]);
    expect(gradescope('whitespace-phong').score).toBe(5);
    const commented = byName['comments-only']!;
    expect(commented.models.gouraud!.error!.message).toBe(
      'comments-only/gouraud.vert.glsl holds only comments: the gouraud model earns no points',
    );
    expect(gradescope('comments-only').score).toBe(7);
  });

  it("grades a macOS zip's top folder and the files beside a left-over zip; names a sub-folder and another case", () => {
    const byName = Object.fromEntries(results.submissions.map((s) => [s.name, s]));
    expect(byName['mac-zip']!.passed).toBe(true);
    expect(byName['left-over-zip']!.passed).toBe(true);
    const sub = byName['sub-folder']!;
    expect(Object.values(sub.models).map((m) => m.error?.code)).toEqual([
      'MISSING_FILES',
      'MISSING_FILES',
      'MISSING_FILES',
    ]);
    expect(sub.models.phong!.error!.message).toContain('sub-folder has no phong.vert.glsl and no phong.frag.glsl');
    expect(sub.models.phong!.error!.message).toContain('found shaders/phong.frag.glsl');
    const cased = byName['wrong-case']!;
    expect(cased.models.phong!.error!.message).toBe(
      'wrong-case has no phong.frag.glsl: the phong model is not graded; found Phong.frag.glsl: the config names phong.frag.glsl',
    );
    expect(cased.models.flat!.passed).toBe(true);
    // Every sentence of an error names a file.
    for (const s of results.submissions)
      for (const m of Object.values(s.models)) if (m.error) expect(m.error.message, s.name).toMatch(/\.glsl/);
  });

  it("gives every format the config's total as its maximum and one score; the hidden scene in no student's file", () => {
    for (const s of results.submissions) {
      const gs = gradescope(s.outputName);
      expect(gradescopeProblems(gs), s.name).toEqual([]);
      expect(
        gs.tests.reduce((sum, t) => sum + Math.round(t.max_score * 100), 0),
        s.name,
      ).toBe(1000);
      expect(gs.output, s.name).toContain(`points ${gs.score} of 10.`);
      const pl = prairie(s.outputName);
      expect(prairieLearnProblems(read(`prairielearn/${s.outputName}.json`)), s.name).toEqual([]);
      expect(
        pl.tests.reduce((sum, t) => sum + Math.round(t.max_points * 100), 0),
        s.name,
      ).toBe(1000);
      expect(pl.score * 10, s.name).toBeCloseTo(gs.score, 9);
      const runners = classroom(s.outputName);
      expect(reporterNotice(runners).max, s.name).toBeCloseTo(10, 9);
      expect(reporterNotice(runners).points, s.name).toBeCloseTo(gs.score, 9);
      expect(reporterTable(runners).points, s.name).toBeCloseTo(gs.score, 9);
      // Hidden: after the due date in Gradescope whatever the path; named nowhere a student sees before it.
      expect(
        gs.tests.filter((t) => t.name.includes('jade sphere')).map((t) => t.visibility),
        s.name,
      ).toEqual(['after_due_date', 'after_due_date', 'after_due_date']);
      const shown = gs.tests.filter((t) => t.visibility === 'visible');
      expect(JSON.stringify([gs.output, shown]), s.name).not.toContain('jade');
      expect(read(`prairielearn/${s.outputName}.json`), s.name).not.toContain('jade');
      expect(JSON.stringify(runners), s.name).not.toContain('jade');
    }
  });

  it("grades Gradescope's upload of a macOS zip ({hw3/, __MACOSX/}) as one submission, with its results.json", () => {
    const upload = mkdtempSync(join(tmpdir(), 'autograder-'));
    cpSync(join(klass, 'mac-zip'), join(upload, 'submission'), { recursive: true });
    const file = join(upload, 'results', 'results.json');
    const one = grade(
      join(upload, 'submission'),
      '--config',
      config,
      '--out',
      join(upload, 'out'),
      '--format',
      `gradescope=${file}`,
    );
    expect(one.status, one.stderr).toBe(0);
    expect(existsSync(file)).toBe(true);
    expect((JSON.parse(readFileSync(file, 'utf8')) as Gradescope).score).toBe(10);
    rmSync(upload, { recursive: true, force: true });
  }, 300_000);
});
