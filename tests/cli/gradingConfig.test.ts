// Proves the grading CLI's parts that need no browser: a config is checked with a sentence for each mistake (the
// scene props by the component's own validation), submission folders are found and read (missing files and a bad
// bindings.json become that model's error), shards split a class into disjoint stable shares that cover it, and
// junit.xml / the summary say what results.json holds. It renders nothing (courseFolder.test.ts does).
import { existsSync, mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { UsageError, checkGradingConfig } from '../../packages/shading-viewports/src/cli/gradingConfig';
import { checkGradingConfig as checkProblems } from '../../packages/shading-viewports/src/grading/checkGradingConfig';
import { gradingJsonSchema } from '../../packages/shading-viewports/src/grading/checkGradingConfig';
import { mergeBindings } from '../../packages/shading-viewports/src/grading/mergeBindings';
import { junitXml, summaryLines, type GradingResults } from '../../packages/shading-viewports/src/cli/gradingResults';
import {
  findSubmissionFolders,
  parseShard,
  readSubmission,
  shardOf,
} from '../../packages/shading-viewports/src/cli/submissions';
import { resolveProps } from '../../packages/shading-viewports/src/props/resolveProps';

const MODELS = { phong: { vertex: 'phong.vert.glsl', fragment: 'phong.frag.glsl' } };
const SCENE = { mesh: 'teapot', width: 300, height: 250 };
const check = (config: unknown) => checkGradingConfig(config, '/course', (file) => `/course/${file}`);

describe('grading config', () => {
  it('reads models, bindings, scenes (built-in or file meshes) and fills the defaults', () => {
    const config = check({
      models: MODELS,
      bindings: { uniforms: { uMMatrix: 'modelMatrix' } },
      scenes: [SCENE, { name: 'bunny', mesh: 'meshes/bunny.obj', width: 201.5, height: 333, rotation: [0, 1, 0, 0] }],
    });
    expect(config.scenes).toEqual([
      { name: 'scene 1', mesh: 'teapot', width: 300, height: 250, hidden: false },
      {
        name: 'bunny',
        mesh: '/course/meshes/bunny.obj',
        width: 201.5,
        height: 333,
        rotation: [0, 1, 0, 0],
        hidden: false,
      },
    ]);
    expect([config.points, config.scoring, config.timeLimit, config.mistakes]).toEqual([{}, 'pass', 60, null]);
    expect(config.tolerances).toEqual({
      tolerance: 2,
      maxMeanError: 1,
      maxOffFraction: 0.005,
      minComparedFraction: 0.04,
    });
    expect(config.devicePixelRatio).toBe(1);
    expect(check({ $schema: './grading.schema.json', models: MODELS, scenes: [SCENE] }).scenes).toHaveLength(1);
    expect(config.bindings).toEqual({ uniforms: { uMMatrix: 'modelMatrix' } });
  });
  const mistakes: [string, unknown, RegExp | string][] = [
    ['no models', { scenes: [SCENE] }, /the config's "models" must name at least one of flat, gouraud, phong/],
    [
      'an unknown model',
      { models: { toon: MODELS.phong }, scenes: [SCENE] },
      'models: unknown shading model "toon"; use flat, gouraud, phong',
    ],
    [
      'a model without files',
      { models: { phong: { vertex: 'a.glsl' } }, scenes: [SCENE] },
      /models\.phong must be \{ "vertex": "<file>", "fragment": "<file>" \}/,
    ],
    ['no scenes', { models: MODELS, scenes: [] }, /"scenes" must be a non-empty array/],
    [
      'a scene without a size',
      { models: MODELS, scenes: [{ mesh: 'teapot' }] },
      'scenes[0].width must be a positive number of CSS pixels, got undefined',
    ],
    [
      'a scene key nobody reads',
      { models: MODELS, scenes: [{ ...SCENE, colour: 'red' }] },
      /scenes\[0\]: unknown key "colour"; the keys are name, mesh, width/,
    ],
    [
      'two scenes of one name',
      {
        models: MODELS,
        scenes: [
          { ...SCENE, name: 'a' },
          { ...SCENE, name: 'a' },
        ],
      },
      'two scenes are named "a"; give each scene its own name',
    ],
    [
      'a bad binding',
      { models: MODELS, bindings: { uniforms: { uM: 'modelMatrx' } }, scenes: [SCENE] },
      /^the config: bindings\.uniforms\.uM is "modelMatrx"; use 'modelMatrix'/,
    ],
    [
      'a negative tolerance',
      { models: MODELS, scenes: [SCENE], tolerances: { maxMeanError: -1 } },
      'tolerances.maxMeanError must be a number of 0 or more, got -1',
    ],
    ['a top-level key nobody reads', { models: MODELS, scenes: [SCENE], dpr: 2 }, /the config: unknown key "dpr"/],
    [
      'points of an unknown model',
      { models: MODELS, scenes: [SCENE], points: { toon: 3 } },
      /^points: unknown shading model "toon"/,
    ],
    [
      'negative points',
      { models: MODELS, scenes: [SCENE], points: { phong: -3 } },
      'points.phong must be a number of 0 or more, got -3',
    ],
    [
      'a scoring nobody knows',
      { models: MODELS, scenes: [SCENE], scoring: 'curved' },
      'scoring must be "pass" or "graded", got "curved"',
    ],
    [
      'a hidden that is not a boolean',
      { models: MODELS, scenes: [{ ...SCENE, hidden: 'yes' }] },
      'scenes[0].hidden must be true or false, got "yes"',
    ],
    [
      'a time limit of 0',
      { models: MODELS, scenes: [SCENE], timeLimit: 0 },
      'timeLimit must be a positive number of seconds, got 0',
    ],
  ];
  for (const [what, config, message] of mistakes) {
    it(`refuses ${what} with a sentence`, () => {
      expect(() => check(config)).toThrow(UsageError);
      expect(() => check(config)).toThrow(message);
    });
  }
  it("refuses a scene's light, material or rotation with the component's own sentence", () => {
    for (const props of [
      { material: 'cardboard' },
      { light: { position: [1, 2] } },
      { rotation: [0, 0, 0, 0] },
      { zoom: 0 },
    ]) {
      const sentence = resolveProps(props).errors[0]!;
      expect(() => check({ models: MODELS, scenes: [{ ...SCENE, ...props }] })).toThrow(`scenes[0]: ${sentence}`);
    }
  });
  it('gives every problem as data, and throws nothing (the lab reads the same check)', () => {
    const { config, problems } = checkProblems(
      { models: MODELS, scenes: [{ mesh: 'teapot', width: -1, height: 2, hidden: 1 }], timeLimit: 0, dpr: 2 },
      '/course',
      (file) => file,
    );
    expect(config).toBeNull();
    expect(problems.map((p) => p.name)).toEqual(['the config', 'timeLimit', 'scenes[0].width', 'scenes[0].hidden']);
    expect(problems.every((p) => p.kind === 'config' && p.message.startsWith(p.name))).toBe(true);
  });
  it('writes the same keys, required keys and limits into its JSON Schema (dist/grading.schema.json)', () => {
    const schema = gradingJsonSchema() as {
      properties: Record<string, { description: string; items?: Record<string, unknown> }>;
      required: string[];
      additionalProperties: boolean;
    };
    expect(Object.keys(schema.properties)).toEqual([
      '$schema',
      'models',
      'bindings',
      'scenes',
      'tolerances',
      'devicePixelRatio',
      'points',
      'scoring',
      'timeLimit',
      'mistakes',
    ]);
    expect([schema.required, schema.additionalProperties]).toEqual([['models', 'scenes'], false]);
    const scene = schema.properties.scenes!.items as { properties: Record<string, unknown>; required: string[] };
    expect(Object.keys(scene.properties)).toEqual([
      'name',
      'mesh',
      'width',
      'height',
      'light',
      'zoom',
      'material',
      'scale',
      'normalMatrix',
      'rotation',
      'background',
      'uniforms',
      'points',
      'hidden',
    ]);
    expect(scene.required).toEqual(['mesh', 'width', 'height']);
    expect(scene.properties.width).toMatchObject({ type: 'number', exclusiveMinimum: 0 });
    expect(schema.properties.scoring).toMatchObject({ enum: ['pass', 'graded'] });
    for (const [key, property] of Object.entries(schema.properties)) expect(property.description, key).toMatch(/\w/);
    const built = new URL('../../packages/shading-viewports/dist/grading.schema.json', import.meta.url);
    if (existsSync(built)) expect(JSON.parse(readFileSync(built, 'utf8'))).toEqual(gradingJsonSchema());
  });
  it("merges a submission's own bindings over the course's, name by name", () => {
    expect(
      mergeBindings(
        { attributes: { aPosition: 'position' }, uniforms: { uM: 'modelMatrix', uK: 'ambient' } },
        { uniforms: { uK: 'diffuse' } },
      ),
    ).toEqual({
      attributes: { aPosition: 'position' },
      uniforms: { uM: 'modelMatrix', uK: 'diffuse' },
    });
  });
});

describe('submissions and shards', () => {
  const course = mkdtempSync(join(tmpdir(), 'shading-viewports-course-'));
  const config = check({
    models: { ...MODELS, gouraud: { vertex: 'g.vert', fragment: 'g.frag' } },
    bindings: { uniforms: { uK: 'ambient' } },
    scenes: [SCENE],
  });
  const students = ['carol', 'alice', 'bob', 'dave', 'erin'];
  for (const name of students) {
    mkdirSync(join(course, 'class', name), { recursive: true });
    writeFileSync(join(course, 'class', name, 'phong.vert.glsl'), `// ${name}\nvoid main() {}`);
    writeFileSync(join(course, 'class', name, 'phong.frag.glsl'), `// ${name}\nvoid main() {}`);
  }
  writeFileSync(
    join(course, 'class', 'bob', 'bindings.json'),
    '{ "uniforms": { "uK": "diffuse", "uN": "normalMatrix" } }',
  );
  writeFileSync(join(course, 'class', 'dave', 'bindings.json'), '{ "uniforms": { "uK": "colour" } }');
  writeFileSync(join(course, 'class', 'erin', 'bindings.json'), '{ uniforms: ');

  it('finds the submissions of a class folder in name order, and takes a folder holding model files as one submission', () => {
    const found = findSubmissionFolders([join(course, 'class')], config).map((f) => f.split('/').pop());
    expect(found).toEqual(['alice', 'bob', 'carol', 'dave', 'erin']);
    expect(findSubmissionFolders([join(course, 'class', 'bob')], config).map((f) => f.split('/').pop())).toEqual([
      'bob',
    ]);
    expect(() => findSubmissionFolders([join(course, 'nowhere')], config)).toThrow(/is not a folder/);
  });
  it("reads each model's files and bindings; missing files and a bad bindings.json are that model's error", () => {
    const bob = readSubmission(join(course, 'class', 'bob'), config);
    expect(bob.programs.phong).toEqual({
      vertexShader: '// bob\nvoid main() {}',
      fragmentShader: '// bob\nvoid main() {}',
      bindings: { attributes: {}, uniforms: { uK: 'diffuse', uN: 'normalMatrix' } },
    });
    expect(bob.errors.gouraud).toEqual({
      code: 'MISSING_FILES',
      message:
        'bob has no g.vert and no g.frag: the gouraud model is not graded; it holds bindings.json, phong.frag.glsl, phong.vert.glsl',
      log: '',
    });
    const dave = readSubmission(join(course, 'class', 'dave'), config);
    expect(dave.errors.phong?.code).toBe('BINDINGS_INVALID');
    expect(dave.errors.phong?.message).toMatch(
      /^dave\/bindings\.json: bindings\.uniforms\.uK is "colour"; use 'modelMatrix'/,
    );
    expect(readSubmission(join(course, 'class', 'erin'), config).errors.phong?.message).toMatch(
      /^erin\/bindings\.json is not valid JSON/,
    );
  });
  it('splits a class into n disjoint shares that cover it, the same on every run', () => {
    const all = findSubmissionFolders([join(course, 'class')], config);
    for (const n of [1, 2, 3, 5, 7]) {
      const shares = Array.from({ length: n }, (_, i) => shardOf(all, { index: i + 1, count: n }));
      expect(shares.flat().sort()).toEqual([...all].sort());
      expect(new Set(shares.flat()).size).toBe(all.length);
      expect(Math.max(...shares.map((s) => s.length)) - Math.min(...shares.map((s) => s.length))).toBeLessThanOrEqual(
        1,
      );
    }
    expect(shardOf(all, { index: 2, count: 2 }).map((f) => f.split('/').pop())).toEqual(['bob', 'dave']);
  });
  it('reads --shard i/n, and refuses anything else with a sentence', () => {
    expect(parseShard('2/4')).toEqual({ index: 2, count: 4 });
    expect(parseShard(undefined)).toBeNull();
    for (const bad of ['0/4', '5/4', '2', 'a/b'])
      expect(() => parseShard(bad)).toThrow(`--shard must be i/n with 1 ≤ i ≤ n, such as --shard 2/4, got "${bad}"`);
  });
});

describe('junit.xml and the summary', () => {
  const scene = (passed: boolean, failures: string[] = []) => ({
    name: 'teapot <1>',
    meanError: passed ? 0.01 : 3,
    offFraction: passed ? 0 : 0.1,
    worstError: 9,
    compared: 900,
    passed,
    failures,
    width: 30,
    height: 30,
    pictures: null,
    points: passed ? 1 : 0,
    maxPoints: 1,
    hidden: false,
    diagnosis: null,
  });
  const results: GradingResults = {
    passed: false,
    scenes: [{ name: 'teapot <1>', mesh: 'teapot', width: 30, height: 30 }],
    shard: '1/2',
    submissions: [
      {
        name: 'alice',
        outputName: 'alice',
        passed: true,
        seconds: 2,
        score: 1,
        maxScore: 1,
        models: { phong: { passed: true, error: null, scenes: [scene(true)], points: 1, maxPoints: 1 } },
      },
      {
        name: 'bob & co',
        outputName: 'bob_co-0',
        passed: false,
        seconds: 4,
        score: 0,
        maxScore: 2,
        models: {
          phong: {
            passed: false,
            error: null,
            scenes: [scene(false, ['mean error 3.000 levels is above 1'])],
            points: 0,
            maxPoints: 1,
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
            maxPoints: 1,
          },
        },
      },
    ],
  };
  it('has one test case per submission and model, with failures and errors and their sentences, escaped', () => {
    const xml = junitXml(results);
    expect(xml.match(/<testcase /g)).toHaveLength(3);
    expect(xml).toContain('<testsuites name="shading-viewports grade" tests="3" failures="1" errors="1">');
    expect(xml).toContain('<testcase classname="alice" name="phong" time="2.000" />');
    expect(xml).toContain('classname="bob &amp; co" name="phong"');
    expect(xml).toContain(
      '<failure type="REFERENCE_MISMATCH" message="1 of 1 scenes differ from the reference">teapot &lt;1&gt;: mean error 3.000 levels is above 1</failure>',
    );
    expect(xml).toContain('<error type="SHADER_COMPILE" message="Flat shading: your fragmentShader did not compile.">');
    expect(xml).toContain('ERROR: 0:5: &apos;dFdx&apos;');
  });
  it('names the diagnosed mistake in the failure', () => {
    const diagnosed = {
      ...scene(false, ['mean error 3.000 levels is above 1']),
      diagnosis: {
        mistake: 'no-ambient',
        description: 'no ambient term',
        mistakeMean: 0.04,
        correctMean: 26,
        picture: 'pictures/mistakes/x.png',
      },
    };
    const xml = junitXml({
      ...results,
      submissions: [
        {
          ...results.submissions[1]!,
          models: { phong: { passed: false, error: null, scenes: [diagnosed], points: 0, maxPoints: 1 } },
        },
      ],
    });
    expect(xml).toContain(
      'teapot &lt;1&gt;: mean error 3.000 levels is above 1; matches &quot;no ambient term&quot; at a mean of 0.0 levels (the correct shading: 26.0)</failure>',
    );
  });
  it("sums up each submission, and gives one time per submission: the run's over the submissions", () => {
    expect(summaryLines(results, 6.5)).toEqual([
      'PASS alice: phong pass',
      'FAIL bob & co: phong FAIL, flat SHADER_COMPILE',
      '1 of 2 submissions passed (shard 1/2); 6.5 s in all, 3.3 s per submission (2 models × 1 scenes)',
    ]);
  });
});
