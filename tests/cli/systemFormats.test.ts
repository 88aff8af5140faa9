// Proves that each grading system's file, built from a class's results, fits that system's documented schema
// (systemSchemas.ts, written from the fields the systems document): Gradescope's with points, outputs, the diagnosis
// and a hidden scene's visibility; PrairieLearn's within 1 MB with its pictures as data URIs; GitHub Classroom's
// base64; and that points per model and scene and graded scoring give the hand-worked numbers. It renders nothing:
// the recipes' scripts write these files from a real run in courseFolder.test.ts.
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { encodePng } from '../../packages/shading-viewports/src/cli/encodePng';
import { githubClassroomResults } from '../../packages/shading-viewports/src/cli/formats/githubClassroomResults';
import { gradescopeResults } from '../../packages/shading-viewports/src/cli/formats/gradescopeResults';
import { parseFormats } from '../../packages/shading-viewports/src/cli/formats/parseFormats';
import { prairieLearnResults } from '../../packages/shading-viewports/src/cli/formats/prairieLearnResults';
import { checkGradingConfig } from '../../packages/shading-viewports/src/cli/gradingConfig';
import type { SceneResult, SubmissionResult } from '../../packages/shading-viewports/src/cli/gradingResults';
import { sceneShare } from '../../packages/shading-viewports/src/cli/sceneShare';
import { scenePoints } from '../../packages/shading-viewports/src/cli/scenePoints';
import { githubClassroomProblems, gradescopeProblems, prairieLearnProblems } from './systemSchemas';

const folder = mkdtempSync(join(tmpdir(), 'formats-'));
afterAll(() => rmSync(folder, { recursive: true, force: true }));
/** A 300 × 300 PNG of noise (it does not compress: about 360 kB). */
function noisePng(file: string): string {
  let state = 2463534242;
  const next = () => ((state ^= state << 13), (state ^= state >>> 17), (state ^= state << 5), (state >>> 0) & 255);
  const pixels = new Uint8ClampedArray(300 * 300 * 4).map((_, i) => (i % 4 === 3 ? 255 : next()));
  mkdirSync(join(folder, 'pictures'), { recursive: true });
  writeFileSync(join(folder, file), encodePng(300, 300, pixels));
  return file;
}
const pictures = {
  submission: noisePng('pictures/a.png'),
  reference: noisePng('pictures/b.png'),
  difference: noisePng('pictures/c.png'),
};
const scene = (name: string, passed: boolean, extra: Partial<SceneResult> = {}): SceneResult => ({
  name,
  meanError: passed ? 0.01 : 7.5,
  offFraction: passed ? 0 : 0.2,
  worstError: passed ? 1 : 70,
  compared: 9000,
  passed,
  failures: passed ? [] : ['mean error 7.500 levels is above 1'],
  width: 300,
  height: 300,
  pictures,
  points: passed ? 2 : 0,
  maxPoints: 2,
  hidden: false,
  diagnosis: null,
  ...extra,
});
const submission: SubmissionResult = {
  name: 'alice',
  outputName: 'alice',
  passed: false,
  seconds: 3,
  score: 4,
  maxScore: 10,
  models: {
    phong: {
      passed: false,
      error: null,
      points: 4,
      maxPoints: 6,
      scenes: [
        scene('teapot', true),
        scene('turned', false, {
          diagnosis: {
            mistake: 'reflect-sign',
            description: 'reflect(L, N) in place of reflect(-L, N)',
            mistakeMean: 0.04,
            correctMean: 7.5,
            picture: noisePng('pictures/d.png'),
          },
        }),
        scene('secret', true, { hidden: true }),
      ],
    },
    flat: {
      passed: false,
      error: {
        code: 'SHADER_COMPILE',
        message: 'Flat shading: your fragmentShader did not compile.',
        log: "ERROR: 0:5: 'dFdx'",
      },
      scenes: [],
      points: 0,
      maxPoints: 4,
    },
  },
};
const scenes = [{ name: 'teapot' }, { name: 'turned' }, { name: 'secret' }];

describe("each system's file", () => {
  it("Gradescope: fits its schema, with each test's points, output, diagnosis and visibility", () => {
    const file = gradescopeResults(submission, scenes);
    expect(gradescopeProblems(file)).toEqual([]);
    const tests = file.tests as {
      name: string;
      score: number;
      max_score: number;
      status: string;
      output: string;
      visibility: string;
    }[];
    expect(tests.map((t) => [t.name, t.score, t.max_score, t.status, t.visibility])).toEqual([
      ['phong: teapot', 2, 2, 'passed', 'visible'],
      ['phong: turned', 0, 2, 'failed', 'visible'],
      ['phong: secret', 2, 2, 'passed', 'after_due_date'],
      ['flat: teapot', 0, 1.333, 'failed', 'visible'],
      ['flat: turned', 0, 1.333, 'failed', 'visible'],
      ['flat: secret', 0, 1.333, 'failed', 'visible'],
    ]);
    expect(file.score).toBe(4);
    expect(tests[1]!.output).toContain(
      'Diagnosis: matches "reflect(L, N) in place of reflect(-L, N)" at a mean of 0.0 levels; the correct shading is 7.5 levels away.',
    );
    expect(tests[3]!.output).toContain(
      "SHADER_COMPILE\nFlat shading: your fragmentShader did not compile.\nERROR: 0:5: 'dFdx'",
    );
  });

  it("PrairieLearn: fits its schema within 1 MB, the failing scene's pictures as data URIs as far as they fit", () => {
    const text = JSON.stringify(prairieLearnResults(submission, scenes, folder));
    expect(prairieLearnProblems(text)).toEqual([]);
    const file = JSON.parse(text) as {
      score: number;
      message: string;
      images: { label: string }[];
      tests: { name: string; output: string }[];
    };
    expect(file.score).toBe(0.4);
    // Four pictures of about 480 kB each as base64: two fit.
    expect(file.images.map((i) => i.label)).toEqual(['phong, turned: your picture', 'phong, turned: reference']);
    expect(file.message).toContain('2 pictures left out');
    expect(file.tests.find((t) => t.name === 'phong: secret')!.output).toBe('');
  });

  it('GitHub Classroom: base64 of its schema; a hidden scene keeps its score, not its output', () => {
    const base64 = Buffer.from(JSON.stringify(githubClassroomResults(submission, scenes))).toString('base64');
    expect(githubClassroomProblems(base64)).toEqual([]);
    const file = JSON.parse(Buffer.from(base64, 'base64').toString()) as {
      max_score: number;
      tests: { name: string; score: number; status: string; message: string }[];
    };
    expect(file.max_score).toBe(10);
    const secret = file.tests.find((t) => t.name === 'phong: secret')!;
    expect([secret.score, secret.status, secret.message]).toEqual([
      2,
      'pass',
      'This scene is hidden until after the due date; it is graded.',
    ]);
    expect(file.tests.filter((t) => t.status === 'error')).toHaveLength(3);
  });

  it('the schema checks themselves find what is wrong', () => {
    expect(
      gradescopeProblems({
        tests: [{ name: 'x', score: '1', max_score: 1, status: 'ok', output: '', visibility: 'visible' }],
      }),
    ).toEqual(['results.score is missing', 'tests[0].score is "1"', 'tests[0].status is "ok"']);
    expect(
      prairieLearnProblems(JSON.stringify({ gradable: true, score: 2, images: [{ label: 'a', url: 'http://x' }] })),
    ).toEqual(['results.score is 2', 'images[0].url is "http://x"']);
    expect(prairieLearnProblems(JSON.stringify({ gradable: true, score: 1, pad: 'x'.repeat(1_000_001) }))[0]).toMatch(
      /more than 1 MB/,
    );
    expect(githubClassroomProblems('{"max_score": 1}')).toEqual(['the result is not base64']);
  });
});

describe('points', () => {
  const config = checkGradingConfig(
    {
      models: {
        phong: { vertex: 'a', fragment: 'b' },
        flat: { vertex: 'c', fragment: 'd' },
        gouraud: { vertex: 'e', fragment: 'f' },
      },
      scenes: [
        { mesh: 'teapot', width: 9, height: 9, points: { phong: 6 } },
        { mesh: 'teapot', width: 9, height: 9, name: 'b' },
        { mesh: 'teapot', width: 9, height: 9, name: 'c', points: 1 },
      ],
      points: { phong: 10, flat: 4 },
    },
    '/',
    (f) => f,
  );
  it("gives a scene its own points, else a share of what its model's points leave, else 1", () => {
    expect([0, 1, 2].map((i) => scenePoints(config, i, 'phong'))).toEqual([6, 3, 1]);
    expect([0, 1, 2].map((i) => scenePoints(config, i, 'flat'))).toEqual([1.5, 1.5, 1]);
    expect([0, 1, 2].map((i) => scenePoints(config, i, 'gouraud'))).toEqual([1, 1, 1]);
  });
  it('earns all or nothing, or with graded scoring a share falling from the limit to ten times it', () => {
    const pass = { scoring: 'pass' as const, tolerances: config.tolerances };
    const graded = { scoring: 'graded' as const, tolerances: { ...config.tolerances, maxMeanError: 1 } };
    expect([sceneShare(true, 0.5, pass), sceneShare(false, 1.5, pass)]).toEqual([1, 0]);
    expect([1, 2.8, 5.5, 10, 30].map((mean) => sceneShare(false, mean, graded))).toEqual([1, 0.8, 0.5, 0, 0]);
  });
  it('reads --format values, several at once, and refuses others', () => {
    expect(parseFormats(['gradescope=/autograder/results/results.json', 'prairielearn,github-classroom'])).toEqual([
      { name: 'gradescope', file: '/autograder/results/results.json' },
      { name: 'prairielearn', file: null },
      { name: 'github-classroom', file: null },
    ]);
    expect(() => parseFormats(['canvas'])).toThrow(
      '--format must be one of gradescope, prairielearn, github-classroom (optionally =<file>), got "canvas"',
    );
  });
});
