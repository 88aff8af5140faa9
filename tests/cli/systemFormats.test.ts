// Proves that each grading system's file, built from a class's results, fits that system's documented schema
// (systemSchemas.ts, written from the fields the systems document): Gradescope's with points, outputs, the diagnosis
// and a hidden scene's visibility; PrairieLearn's within 1 MB with its pictures as data URIs; GitHub Classroom's
// runners; that points per model and scene and graded scoring give the hand-worked numbers, that every format's
// maximum is the config's total and its text the score's number (GitHub Classroom's by its reporter's own two
// sums, written here from its documented arithmetic), and that a hidden scene shows on no path, errors included. It
// renders nothing: the recipes' scripts write these files from a real run in courseFolder.test.ts.
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { encodePng } from '../../packages/shading-viewports/src/cli/encodePng';
import {
  classroomBase64,
  githubClassroomRunners,
  type ClassroomRunner,
} from '../../packages/shading-viewports/src/cli/formats/githubClassroomResults';
import { largestRemainder } from '../../packages/shading-viewports/src/cli/formats/largestRemainder';
import { gradescopeResults } from '../../packages/shading-viewports/src/cli/formats/gradescopeResults';
import { parseFormats } from '../../packages/shading-viewports/src/cli/formats/parseFormats';
import { prairieLearnResults } from '../../packages/shading-viewports/src/cli/formats/prairieLearnResults';
import { checkGradingConfig } from '../../packages/shading-viewports/src/cli/gradingConfig';
import {
  summaryLines,
  type SceneResult,
  type SubmissionResult,
} from '../../packages/shading-viewports/src/cli/gradingResults';
import { sceneShare } from '../../packages/shading-viewports/src/cli/sceneShare';
import { scenePoints } from '../../packages/shading-viewports/src/cli/scenePoints';
import {
  githubClassroomProblems,
  gradescopeProblems,
  prairieLearnProblems,
  reporterNotice,
  reporterTable,
} from './systemSchemas';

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
            mistake: 'mirrored-highlight',
            description: 'the highlight is mirrored: the sign of R·V is flipped (check R = reflect(-L, N) and V = -P)',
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
const scenes = [{ name: 'teapot' }, { name: 'turned' }, { name: 'secret', hidden: true }];

const decoded = (base64: Record<string, string>) =>
  Object.values(base64).map((b) => JSON.parse(Buffer.from(b, 'base64').toString('utf8')) as ClassroomRunner['result']);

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
    // flat's 4 points over three scenes: 1.34, 1.33, 1.33 (largest remainder), so the maxima sum to 10.
    expect(tests.map((t) => [t.name, t.score, t.max_score, t.status, t.visibility])).toEqual([
      ['phong: teapot', 2, 2, 'passed', 'visible'],
      ['phong: turned', 0, 2, 'failed', 'visible'],
      ['phong: secret', 2, 2, 'passed', 'after_due_date'],
      ['flat: teapot', 0, 1.34, 'failed', 'visible'],
      ['flat: turned', 0, 1.33, 'failed', 'visible'],
      ['flat: secret', 0, 1.33, 'failed', 'after_due_date'],
    ]);
    expect(file.score).toBe(4);
    // The top output counts the visible tests only: the hidden ones' pass or fail is not in it.
    expect(file.output).toBe('1 of 4 visible tests passed (2 more are shown after the due date); points 4 of 10.');
    expect(tests[1]!.output).toContain(
      'Diagnosis: matches "the highlight is mirrored: the sign of R·V is flipped (check R = reflect(-L, N) and V = -P)" at a mean of 0.0 levels; the correct shading is 7.5 levels away.',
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
    // The hidden scene is one test of its points only, in any model, compile errors included.
    expect(file.tests.map((t) => t.name)).toEqual([
      'phong: teapot',
      'phong: turned',
      'flat: teapot',
      'flat: turned',
      'hidden scenes',
    ]);
    expect(text).not.toContain('secret');
  });

  it('PrairieLearn: a program that does not compile is gradable: false (the attempt does not count), else gradable', () => {
    const notCompiled = prairieLearnResults(submission, scenes, folder) as { gradable: boolean; message: string };
    expect(notCompiled.gradable).toBe(false);
    expect(notCompiled.message).toMatch(
      /^Not graded: flat did not compile \(the tests say where\); fix it and submit again/,
    );
    const compiled = { ...submission, models: { phong: submission.models.phong! } };
    const graded = prairieLearnResults(compiled, scenes, folder) as { gradable: boolean; message: string };
    expect(graded.gradable).toBe(true);
    expect(graded.message).not.toContain('Not graded');
  });

  it("GitHub Classroom: runners of its schema, one test each, that the reporter's notice and table count alike", () => {
    const runners = githubClassroomRunners(submission, scenes);
    const base64 = classroomBase64(runners);
    for (const text of Object.values(base64)) expect(githubClassroomProblems(text)).toEqual([]);
    expect(runners.map((r) => [r.name, r.result.status, r.result.max_score, r.result.tests[0]!.score])).toEqual([
      ['phong1', 'pass', 2, 2],
      ['phong2', 'fail', 2, 0],
      ['flat1', 'error', 1.34, 0],
      ['flat2', 'error', 1.33, 0],
      ['hidden', 'pass', 2, 2],
      ['hiddenlost', 'fail', 1.33, 0],
    ]);
    const results = decoded(base64);
    expect(reporterNotice(results)).toEqual({ points: 4, max: 10 });
    expect(reporterTable(results)).toEqual({ points: 4, max: 10 });
    // The hidden scene: points only, named by no runner, test or message.
    expect(JSON.stringify(results)).not.toContain('secret');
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
    // A scene that failed earns at most 90 %, even failing by its share of pixels with a mean under the limit.
    expect([0.5, 1, 2.8, 5.5, 10, 30].map((mean) => sceneShare(false, mean, graded))).toEqual([
      0.9, 0.9, 0.8, 0.5, 0, 0,
    ]);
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

describe('points that add up, and hidden scenes on every path', () => {
  const config = checkGradingConfig(
    {
      models: {
        flat: { vertex: 'a', fragment: 'b' },
        gouraud: { vertex: 'c', fragment: 'd' },
        phong: { vertex: 'e', fragment: 'f' },
      },
      scenes: [
        { mesh: 'teapot', width: 9, height: 9, name: 'one' },
        { mesh: 'teapot', width: 9, height: 9, name: 'two' },
        { mesh: 'sphere', width: 9, height: 9, name: 'jade sphere', hidden: true },
      ],
      points: { flat: 2, gouraud: 3, phong: 5 },
      scoring: 'graded',
    },
    '/',
    (f) => f,
  );
  const models = ['flat', 'gouraud', 'phong'] as const;
  const resultScenes = config.scenes.map((s, i) => ({
    name: s.name,
    mesh: s.mesh,
    width: 9,
    height: 9,
    hidden: s.hidden,
    points: Object.fromEntries(models.map((m) => [m, scenePoints(config, i, m)])),
  }));
  /** A submission drawn in every scene with these mean errors (graded scoring), as gradeSubmission scores it. */
  const drawn = (means: number[][]): SubmissionResult => {
    const result: SubmissionResult = {
      name: 'ana',
      outputName: 'ana',
      passed: false,
      seconds: 1,
      score: 0,
      maxScore: 0,
      models: {},
    };
    for (const [k, model] of models.entries()) {
      const sceneResults = config.scenes.map((s, i) => {
        const mean = means[k]![i]!;
        const maxPoints = scenePoints(config, i, model);
        return scene(s.name, mean <= 1, {
          meanError: mean,
          maxPoints,
          points: maxPoints * sceneShare(mean <= 1, mean, config),
          hidden: s.hidden,
        });
      });
      const points = sceneResults.reduce((sum, r) => sum + r.points, 0);
      const maxPoints = sceneResults.reduce((sum, r) => sum + r.maxPoints, 0);
      result.models[model] = { passed: false, error: null, scenes: sceneResults, points, maxPoints };
      result.score += points;
      result.maxScore += maxPoints;
    }
    return result;
  };

  it('rounds shares by largest remainder so that they sum to the total', () => {
    expect(largestRemainder([2 / 3, 2 / 3, 2 / 3], 2)).toEqual([0.67, 0.67, 0.66]);
    expect(largestRemainder([5 / 3, 5 / 3, 5 / 3], 5)).toEqual([1.67, 1.67, 1.66]);
    expect(
      largestRemainder([1 / 7, 1 / 7, 1 / 7, 1 / 7, 1 / 7, 1 / 7, 1 / 7], 1).reduce((a, b) => a + b * 100, 0),
    ).toBe(100);
  });

  it("gives every format the config's total as its maximum and one score, which its text says", () => {
    // Points 2/3/5 over three scenes, graded scoring with partial credit: the case that summed to 10.002 and said 4.95
    // for a score of 4.955.
    const submission = drawn([
      [0.2, 3.1, 0.4],
      [4.4, 0.3, 1.7],
      [0.5, 2.2, 6.6],
    ]);
    const gradescope = gradescopeResults(submission, resultScenes) as {
      score: number;
      output: string;
      tests: { score: number; max_score: number; status: string }[];
    };
    // Each model's share of its points in each scene, rounded so that each model's sum to its points: 2, 3 and 5.
    expect(gradescope.tests.map((t) => t.max_score)).toEqual([0.67, 0.67, 0.66, 1, 1, 1, 1.67, 1.67, 1.66]);
    expect(gradescope.tests.reduce((sum, t) => sum + Math.round(t.max_score * 100), 0)).toBe(1000);
    expect(gradescope.tests.reduce((sum, t) => sum + t.max_score, 0)).toBeCloseTo(10, 9);
    expect(gradescope.tests.reduce((sum, t) => sum + t.score, 0)).toBeCloseTo(gradescope.score, 9);
    expect(gradescope.output).toContain(`points ${gradescope.score} of 10.`);
    // Within a rounding of each test of the exact score.
    expect(Math.abs(gradescope.score - submission.score)).toBeLessThan(0.01 * 9);
    const prairie = JSON.parse(JSON.stringify(prairieLearnResults(submission, resultScenes, folder))) as {
      score: number;
      message: string;
      tests: { points: number; max_points: number }[];
    };
    expect(prairie.tests.reduce((sum, t) => sum + Math.round(t.max_points * 100), 0)).toBe(1000);
    expect(prairie.score * 10).toBeCloseTo(gradescope.score, 9);
    expect(prairie.message).toContain(`points ${gradescope.score} of 10.`);
    const classroom = decoded(classroomBase64(githubClassroomRunners(submission, resultScenes)));
    const notice = reporterNotice(classroom);
    const table = reporterTable(classroom);
    expect(notice.points).toBeCloseTo(gradescope.score, 9);
    expect(table.points).toBeCloseTo(gradescope.score, 9);
    expect(notice.max).toBeCloseTo(10, 9);
    expect(table.max).toBeCloseTo(10, 9);
    // A test that did not pass never shows all its points, in any format.
    for (const t of gradescope.tests) if (t.status === 'failed') expect(t.score).toBeLessThan(t.max_score);
    for (const r of classroom) for (const t of r.tests) if (t.status !== 'pass') expect(t.score).toBe(0);
  });

  it('never shows a failed test with full points, even from a result that gave them', () => {
    const submission = drawn([
      [0.1, 0.1, 0.1],
      [0.1, 0.1, 0.1],
      [0.1, 0.1, 0.1],
    ]);
    // Failed by its share of pixels off, mean under the limit: older results gave it every point.
    const failed = submission.models.phong!.scenes[0]!;
    Object.assign(failed, {
      passed: false,
      points: failed.maxPoints,
      failures: ['2.00 % of pixels are more than 2 levels off'],
    });
    const test = (
      gradescopeResults(submission, resultScenes).tests as {
        name: string;
        score: number;
        max_score: number;
        status: string;
      }[]
    ).find((t) => t.name === 'phong: one')!;
    expect([test.status, test.score, test.max_score]).toEqual(['failed', 1.66, 1.67]);
  });

  it('names no hidden scene and shows no pass or fail of it on an error path (EMPTY_FOLDER, SHADER_COMPILE)', () => {
    const error = { code: 'EMPTY_FOLDER', message: 'ana is an empty folder: nothing was handed in', log: '' };
    const empty: SubmissionResult = {
      name: 'ana',
      outputName: 'ana',
      passed: false,
      seconds: 0,
      score: 0,
      maxScore: 10,
      models: Object.fromEntries(
        models.map((m) => [m, { passed: false, error, scenes: [], points: 0, maxPoints: config.points[m]! }]),
      ),
    };
    const compiled = drawn([
      [0.1, 0.1, 0.1],
      [0.1, 0.1, 0.1],
      [0.1, 0.1, 0.1],
    ]);
    compiled.models.gouraud = {
      passed: false,
      error: {
        code: 'SHADER_COMPILE',
        message: 'Gouraud shading: your fragmentShader did not compile.',
        log: 'ERROR: 0:3',
      },
      scenes: [],
      points: 0,
      maxPoints: 3,
    };
    for (const submission of [empty, compiled]) {
      const gradescope = gradescopeResults(submission, resultScenes) as {
        output: string;
        tests: { name: string; visibility: string; max_score: number }[];
      };
      expect(gradescope.tests.filter((t) => t.name.includes('jade sphere')).map((t) => t.visibility)).toEqual([
        'after_due_date',
        'after_due_date',
        'after_due_date',
      ]);
      expect(
        gradescope.tests
          .filter((t) => t.visibility === 'visible')
          .map((t) => t.name)
          .join(),
      ).not.toContain('jade');
      expect(gradescope.output).not.toContain('jade');
      expect(gradescope.tests.reduce((sum, t) => sum + Math.round(t.max_score * 100), 0)).toBe(1000);
      expect(JSON.stringify(prairieLearnResults(submission, resultScenes, folder))).not.toContain('jade');
      const runners = githubClassroomRunners(submission, resultScenes);
      expect(JSON.stringify(runners)).not.toContain('jade');
      expect(reporterNotice(runners.map((r) => r.result)).max).toBeCloseTo(10, 9);
    }
  });

  it("prints no hidden scene's pass or fail (a workflow's log shows the student what the CLI prints)", () => {
    const failedHidden = drawn([
      [0.1, 0.1, 5],
      [0.1, 0.1, 0.1],
      [0.1, 0.1, 0.1],
    ]);
    expect(summaryLines({ passed: false, scenes: resultScenes, shard: null, submissions: [failedHidden] }, 2)).toEqual([
      'PASS ana: flat pass, gouraud pass, phong pass (visible scenes; the hidden ones are in results.json)',
      '1 of 1 submissions passed the visible scenes; 2.0 s in all, 2.0 s per submission (3 models × 3 scenes)',
    ]);
  });
});
