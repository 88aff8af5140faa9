// Proves that lab.html opened with a grading config judges what the grading CLI judges: on seeded random configs whose
// scenes have odd, non-square and fractional sizes (none the lab's own 300 × 300), random lights, materials, turns
// and zooms, a page that restores a student's work through the element's properties (`sources`, `bindings`, then a
// partial `state` for each scene) gets, in every scene, the CLI's mean error and off fraction to 3 decimals, the
// same number of pixels compared and the same pass, under the config scene's name, at the config scene's size. It
// also proves that no verdict is fired before the config's scenes are known (the config is answered late on purpose).
// It does not test the scene menu (lab.spec.ts does), hidden scenes, or a device pixel ratio other than 1.
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from '@playwright/test';
import { MATERIAL_PRESET_NAMES } from '../../packages/shading-viewports/src/core/materialPresets';
import { seededRandom } from '../oracles/seededRandom';
import { EMBED_URL, expect, test } from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;
const SUBMISSIONS = 'tests/fixtures/submissions';
const MESHES = ['teapot', 'sphere', 'cube', 'cylinder'];
const COURSE = JSON.parse(readFileSync(join(SUBMISSIONS, 'grading.config.json'), 'utf8')) as {
  models: Record<string, { vertex: string; fragment: string }>;
  bindings: { attributes: Record<string, string>; uniforms: Record<string, string> };
};

type Verdict = {
  model: string;
  scene: string;
  meanError: number;
  offFraction: number;
  compared: number;
  passed: boolean;
};
type Scene = Record<string, unknown> & { name: string; mesh: string; width: number; height: number };
type LabElement = HTMLElement & {
  sources?: unknown;
  bindings?: unknown;
  state?: unknown;
  getState(): { sceneIndex: number; scene: { width: number; height: number; mesh: string } };
  verdicts(): Record<string, Verdict>;
};

/** A CSS size of 150–349 pixels: odd (a whole number), fractional, or either. */
function size(random: () => number, kind: 'odd' | 'fractional'): number {
  const whole = 150 + Math.floor(random() * 200);
  return kind === 'odd' ? whole | 1 : whole + [0.25, 0.5, 0.75][Math.floor(random() * 3)]!;
}

/** A random unit quaternion [x, y, z, w]. */
function turn(random: () => number): [number, number, number, number] {
  const q = [0, 0, 0, 0].map(() => random() * 2 - 1);
  const length = Math.hypot(...q) || 1;
  return q.map((c) => Number((c / length).toFixed(4))) as [number, number, number, number];
}

const hex = (random: () => number) =>
  `#${Math.floor(random() * 0xffffff)
    .toString(16)
    .padStart(6, '0')}`;

/** A config of three scenes: odd × odd, fractional × fractional, odd × fractional; never square. */
function randomConfig(seed: number) {
  const random = seededRandom(seed);
  const kinds = [
    ['odd', 'odd'],
    ['fractional', 'fractional'],
    ['odd', 'fractional'],
  ] as const;
  const scenes: Scene[] = kinds.map(([w, h], i) => {
    const width = size(random, w);
    let height = size(random, h);
    if (height === width) height += 2;
    const mesh = MESHES[Math.floor(random() * MESHES.length)]!;
    const material =
      random() < 0.5
        ? MATERIAL_PRESET_NAMES[Math.floor(random() * MATERIAL_PRESET_NAMES.length)]!
        : {
            ambient: hex(random),
            diffuse: hex(random),
            specular: hex(random),
            shininess: 4 + Math.floor(random() * 60),
          };
    const position = [random() * 10 - 5, random() * 10 - 5, 2 + random() * 5].map((c) => Number(c.toFixed(2)));
    return {
      name: `seed ${seed} scene ${i}: ${mesh}, ${width} x ${height}`,
      mesh,
      width,
      height,
      light: { position, color: random() < 0.5 ? '#ffffff' : hex(random) },
      material,
      rotation: turn(random),
      zoom: Number((0.8 + random() * 0.5).toFixed(2)),
    };
  });
  return { models: COURSE.models, bindings: COURSE.bindings, scenes };
}

function sourcesOf(folder: string) {
  const read = (model: string, stage: 'vert' | 'frag') =>
    readFileSync(join(SUBMISSIONS, folder, `${model}.${stage}.glsl`), 'utf8');
  return Object.fromEntries(
    MODELS.map((model) => [model, { vertexShader: read(model, 'vert'), fragmentShader: read(model, 'frag') }]),
  );
}

/** The CLI's verdicts (`grade --config`) on `folder`'s six files with `bindings` as bindings.json, by scene and model. */
function gradeWithCli(config: object, folder: string, bindings: object): Map<string, Verdict> {
  const work = mkdtempSync(join(tmpdir(), 'lab-parity-'));
  const student = join(work, 'class', 'student');
  mkdirSync(student, { recursive: true });
  for (const model of MODELS)
    for (const stage of ['vert', 'frag'])
      writeFileSync(
        join(student, `${model}.${stage}.glsl`),
        readFileSync(join(SUBMISSIONS, folder, `${model}.${stage}.glsl`)),
      );
  writeFileSync(join(student, 'bindings.json'), JSON.stringify(bindings));
  writeFileSync(join(work, 'grading.config.json'), JSON.stringify(config));
  const out = join(work, 'out');
  const graded = spawnSync(
    'node',
    [
      'packages/shading-viewports/dist/cli.js',
      'grade',
      join(work, 'class'),
      '--config',
      join(work, 'grading.config.json'),
      '--out',
      out,
    ],
    { encoding: 'utf8' },
  );
  // 0: all passed, 1: graded and something failed; 2 would be a usage error.
  expect([0, 1], graded.stderr).toContain(graded.status);
  const results = JSON.parse(readFileSync(join(out, 'results.json'), 'utf8')) as {
    submissions: Array<{ models: Record<string, { scenes: Array<Verdict & { name: string }> }> }>;
  };
  const verdicts = new Map<string, Verdict>();
  for (const model of MODELS)
    for (const scene of results.submissions[0]!.models[model]!.scenes) verdicts.set(`${scene.name}/${model}`, scene);
  return verdicts;
}

/** Records every verdict event, and whether the config had been answered when it came. */
async function recordVerdicts(page: Page, configPath: string) {
  await page.addInitScript((configPath) => {
    const w = window as unknown as { verdicts: unknown[]; configAnswered: boolean };
    w.verdicts = [];
    w.configAnswered = false;
    const fetchBefore = window.fetch.bind(window);
    window.fetch = async (input, init) => {
      const response = await fetchBefore(input, init);
      if (String(input instanceof Request ? input.url : input).includes(configPath)) w.configAnswered = true;
      return response;
    };
    document.addEventListener('verdict', (event) =>
      w.verdicts.push({ ...(event as CustomEvent).detail, afterConfig: w.configAnswered }),
    );
  }, configPath);
}

const verdictEvents = (page: Page) =>
  page.evaluate(() => (window as unknown as { verdicts: Array<Verdict & { afterConfig: boolean }> }).verdicts);

/** Waits until each model has fired a verdict on `scene` after event `from`, and returns the last of each. */
async function verdictsOn(page: Page, scene: string, from: number): Promise<Record<string, Verdict>> {
  await expect
    .poll(
      async () => {
        const events = (await verdictEvents(page)).slice(from).filter((e) => e.scene === scene);
        return MODELS.filter((model) => events.some((e) => e.model === model)).length;
      },
      { timeout: 90_000 },
    )
    .toBe(MODELS.length);
  await page.waitForFunction(() =>
    [...document.querySelectorAll('[data-lab-status]')].every((e) => e.getAttribute('data-lab-status') === 'ok'),
  );
  return page.evaluate(() => (document.querySelector('shading-lab') as LabElement).verdicts());
}

for (const [seed, folder] of [
  [2701, 'own-es300-flipped-specular'],
  [2702, 'own-es300'],
] as const) {
  test(`seed ${seed}: a lab restored through its properties gives the CLI's verdicts in every scene of a random config (${folder})`, async ({
    page,
  }) => {
    test.setTimeout(300_000);
    const config = randomConfig(seed);
    const configPath = `/parity/config-${seed}.json`;
    // The config is answered late: a lab that judged its own scene meanwhile would fire verdicts before it.
    await page.route(`**${configPath}`, async (route) => {
      await new Promise((resolve) => setTimeout(resolve, 2000));
      await route.fulfill({ json: config });
    });
    await recordVerdicts(page, configPath);
    await page.goto(`${EMBED_URL}/dist/lab.html?config=${encodeURIComponent(configPath)}`);
    // The starters' first verdicts, on the config's first scene.
    await verdictsOn(page, config.scenes[0]!.name, 0);

    // A page restoring the student's work: the sources, the bindings, then a partial state per scene.
    const sources = sourcesOf(folder);
    const bindings = COURSE.bindings;
    let from = (await verdictEvents(page)).length;
    await page.evaluate(
      ({ sources, bindings }) => {
        const lab = document.querySelector('shading-lab') as LabElement;
        lab.sources = sources;
        lab.bindings = bindings;
        lab.state = { tab: 'phong.fragment' };
      },
      { sources, bindings },
    );
    const lab: Record<string, Verdict> = {};
    for (const [index, scene] of config.scenes.entries()) {
      if (index > 0) {
        from = (await verdictEvents(page)).length;
        await page.evaluate((index) => {
          (document.querySelector('shading-lab') as LabElement).state = { sceneIndex: index };
        }, index);
      }
      const verdicts = await verdictsOn(page, scene.name, from);
      const state = await page.evaluate(() => (document.querySelector('shading-lab') as LabElement).getState());
      expect(state.sceneIndex).toBe(index);
      expect([state.scene.mesh, state.scene.width, state.scene.height]).toEqual([
        scene.mesh,
        scene.width,
        scene.height,
      ]);
      for (const model of MODELS) {
        expect(verdicts[model]!.scene, `${scene.name}/${model}`).toBe(scene.name);
        lab[`${scene.name}/${model}`] = verdicts[model]!;
      }
    }

    const events = await verdictEvents(page);
    const names = config.scenes.map((scene) => scene.name);
    expect(events.filter((e) => !e.afterConfig || !names.includes(e.scene))).toEqual([]);

    const cli = gradeWithCli(config, folder, bindings);
    expect(cli.size).toBe(config.scenes.length * MODELS.length);
    for (const [key, theirs] of cli) {
      const mine = lab[key];
      expect(mine, key).toBeDefined();
      expect(mine!.meanError.toFixed(3), `${key} mean`).toBe(theirs.meanError.toFixed(3));
      expect(mine!.offFraction.toFixed(3), `${key} off`).toBe(theirs.offFraction.toFixed(3));
      expect(mine!.compared, `${key} compared`).toBe(theirs.compared);
      expect(mine!.passed, `${key} passed`).toBe(theirs.passed);
    }
    // The flipped specular fails somewhere: the numbers compared are not all zero.
    if (folder === 'own-es300-flipped-specular') expect(Object.values(lab).some((v) => !v.passed)).toBe(true);
  });
}
