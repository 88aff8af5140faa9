// Proves the grading CLI grades a course's own models from the config's "models" (docs/models.md): the four example
// models of examples/models/ named by their modules next to the config, graded by the built CLI in Chromium. A
// submission of each model's own GLSL passes every scene (one with the scene's own uniform values), and one with a
// one-line mistake in each model fails with that model's catalogued mistake named. It also proves that a module whose
// model has another name, or that cannot be loaded, is refused with a sentence (exit code 2). It does not run the
// packed package (the course folder tests do that for the built-in models).
import { spawnSync } from 'node:child_process';
import { cpSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import type { GradingResults } from '../../packages/shading-viewports/src/cli/gradingResults';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const cli = join(ROOT, 'packages/shading-viewports/dist/cli.js');
const dir = mkdtempSync(join(tmpdir(), 'example-models-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

// Each model's one-line mistake: the line as the example writes it, the line as the student got it wrong, and the
// catalogued mistake (the module's `mistakes`) it is.
const MISTAKES = {
  toon: ['float band = ceil(lambert * bands) / bands;', 'float band = floor(lambert * bands) / bands;', 'toon-floor'],
  'two-lights': [
    'vec3 light = uPointColors[i] / (1.0 + uAttenuation * d * d);',
    'vec3 light = uPointColors[i] / (1.0 + uAttenuation * d);',
    'attenuation-linear',
  ],
  spotlight: [
    'float outer = coneCos(radians(uSpotAngle));',
    'float outer = coneCos(uSpotAngle);',
    'spot-degrees-as-radians',
  ],
  'cook-torrance': ['float a2 = r * r * r * r;', 'float a2 = r * r;', 'ggx-alpha-roughness'],
} as const;
const NAMES = Object.keys(MISTAKES) as (keyof typeof MISTAKES)[];

/** The course folder: the examples' modules and GLSL as the repository lays them out, and a config beside them. */
function course(models: Record<string, unknown>): string {
  cpSync(join(ROOT, 'examples/models'), join(dir, 'examples/models'), { recursive: true });
  cpSync(join(ROOT, 'shaders/examples'), join(dir, 'shaders/examples'), { recursive: true });
  const config = join(dir, `grading-${Object.keys(models).join('-')}.json`);
  writeFileSync(
    config,
    JSON.stringify({
      models,
      scenes: [
        { name: 'sphere', mesh: 'sphere', width: 161, height: 123 },
        {
          name: 'teapot, own uniforms',
          mesh: 'teapot',
          width: 150,
          height: 171,
          rotation: [0.2, 0.3, 0, 0.93],
          uniforms: {
            toon: { uBands: 3 },
            'two-lights': { uAttenuation: 0.2 },
            spotlight: { uSpotAngle: 14 },
            'cook-torrance': { uRoughness: 0.6, uF0: 0.5 },
          },
        },
      ],
    }),
  );
  return config;
}

const entry = (name: string) => ({
  module: `examples/models/${name}.mjs`,
  vertex: `${name}.vert.glsl`,
  fragment: `${name}.frag.glsl`,
});

/** A submission folder with every model's files, `wrong` ones with their one-line mistake. */
function submission(folder: string, wrong: boolean): string {
  const path = join(dir, 'class', folder);
  mkdirSync(path, { recursive: true });
  for (const name of NAMES) {
    let fragment = readFileSync(join(ROOT, `shaders/examples/${name}.frag.glsl`), 'utf8');
    const [line, mistake] = MISTAKES[name];
    expect(fragment, name).toContain(line);
    if (wrong) fragment = fragment.replace(line, mistake);
    writeFileSync(join(path, `${name}.frag.glsl`), fragment);
    cpSync(join(ROOT, 'shaders/examples/eye.vert.glsl'), join(path, `${name}.vert.glsl`));
  }
  return path;
}

const grade = (config: string, folders: string[], out: string) =>
  spawnSync('node', [cli, 'grade', ...folders, '--config', config, '--out', join(dir, out)], {
    encoding: 'utf8',
    timeout: 600_000,
  });

describe('the CLI grades the example models from the config', () => {
  it('a correct program of each passes every scene; a one-line mistake fails, its catalogued mistake named', () => {
    const config = course(Object.fromEntries(NAMES.map((name) => [name, entry(name)])));
    const run = grade(config, [submission('correct', false), submission('one-line-mistakes', true)], 'out');
    console.log(run.stdout);
    expect(run.status, run.stderr).toBe(1);
    const results = JSON.parse(readFileSync(join(dir, 'out', 'results.json'), 'utf8')) as GradingResults;
    const [correct, wrong] = results.submissions;
    for (const name of NAMES) {
      const good = correct!.models[name]!;
      expect(good.error, name).toBeNull();
      expect(
        good.scenes.map((s) => [s.name, s.passed, s.failures]),
        name,
      ).toEqual([
        ['sphere', true, []],
        ['teapot, own uniforms', true, []],
      ]);
      const bad = wrong!.models[name]!;
      expect(bad.passed, name).toBe(false);
      const failed = bad.scenes.filter((s) => !s.passed);
      expect(failed.length, name).toBeGreaterThan(0);
      expect(
        failed.map((s) => s.diagnosis?.mistake),
        `${name}: ${failed.map((s) => s.failures.join('; ')).join(' | ')}`,
      ).toContain(MISTAKES[name][2]);
    }
  }, 600_000);

  it('refuses a module whose model has another name, and one that cannot be loaded, each with a sentence', () => {
    const config = course({
      cel: entry('toon'),
      spot: { ...entry('spotlight'), module: 'examples/models/nowhere.mjs' },
    });
    const run = grade(config, [submission('refused', false)], 'refused');
    expect(run.status).toBe(2);
    expect(run.stderr).toContain(
      `models.cel: the module ${join(dir, 'examples/models/toon.mjs')} exports the model "toon"; name the entry after it`,
    );
    expect(run.stderr).toMatch(/models\.spot: the module \S+nowhere\.mjs cannot be loaded: /);
  });
});
