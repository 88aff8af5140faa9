// Proves the four example models of examples/models/ (docs/models.md) are whole: each GLSL file compiles as GLSL ES
// 3.00 under glslangValidator behind the declarations three's ShaderMaterial adds, every uniform a model declares is
// in its GLSL with the same type and array size (and the other way round, but for the package's own uniforms), and each
// reference gives the values worked out here by hand at points where the equations are simple. It does not draw: the
// GPU against the references is tests/visual/exampleModels.spec.ts.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { MATERIAL_PRESETS } from '../../packages/shading-viewports/src/core/materialPresets';
import { UNIFORM_TABLE } from '../../packages/shading-viewports/src/props/uniformTable';

const ROOT = join(import.meta.dirname, '../..');
const NAMES = ['toon', 'two-lights', 'spotlight', 'cook-torrance'] as const;

interface ExampleUniform {
  name: string;
  type: string;
  value: unknown;
  count?: number;
}
type Vec = readonly number[];
interface ExampleModel {
  name: string;
  vertexShader: string;
  fragmentShader: string;
  uniforms: ExampleUniform[];
  reference: {
    vertex(p: Vec, n: Vec, u: object): number[];
    fragment(v: Float64Array, face: Vec, u: object): number[];
  };
  mistakes: { id: string; reference: ExampleModel['reference'] }[];
}

const load = async (name: string): Promise<ExampleModel> =>
  ((await import(join(ROOT, 'examples/models', `${name}.mjs`))) as { default: ExampleModel }).default;

// What three's ShaderMaterial puts before a GLSL3 body (its prefix, less the defines these files do not read).
const PREFIX = {
  vert: `#version 300 es
precision highp float;
uniform mat4 modelMatrix; uniform mat4 modelViewMatrix; uniform mat4 projectionMatrix; uniform mat4 viewMatrix;
uniform mat3 normalMatrix; uniform vec3 cameraPosition;
in vec3 position; in vec3 normal; in vec2 uv;
`,
  frag: `#version 300 es
precision highp float;
uniform mat4 viewMatrix; uniform vec3 cameraPosition;
`,
};

/** `uniform <type> <name>[<n>];` of a GLSL text: name → type and array size (1 for a plain uniform). */
function declaredUniforms(source: string): Map<string, { type: string; count: number }> {
  const found = new Map<string, { type: string; count: number }>();
  for (const m of source.matchAll(/^\s*uniform\s+(\w+)\s+(\w+)\s*(?:\[\s*(\d+)\s*\])?\s*;/gm))
    found.set(m[2] as string, { type: m[1] as string, count: m[3] ? Number(m[3]) : 1 });
  return found;
}

const PACKAGE_UNIFORMS = new Set(UNIFORM_TABLE.map((row) => row.name));

describe('the example models', () => {
  it.each(NAMES)('%s: both stages compile as GLSL ES 3.00 (glslangValidator)', async (name) => {
    const model = await load(name);
    const dir = mkdtempSync(join(tmpdir(), 'sv-example-'));
    for (const [stage, source] of [
      ['vert', model.vertexShader],
      ['frag', model.fragmentShader],
    ] as const) {
      const file = join(dir, `${name}.${stage}`);
      writeFileSync(file, PREFIX[stage] + source);
      // It exits non-zero on an error (execFileSync throws, with the log).
      execFileSync('glslangValidator', [file], { encoding: 'utf8' });
    }
  });

  it.each(NAMES)(
    '%s: its GLSL is read from shaders/examples/, and each uniform matches its declaration',
    async (name) => {
      const model = await load(name);
      expect(model.fragmentShader).toBe(readFileSync(join(ROOT, `shaders/examples/${name}.frag.glsl`), 'utf8'));
      expect(model.vertexShader).toBe(readFileSync(join(ROOT, 'shaders/examples/eye.vert.glsl'), 'utf8'));
      const declared = declaredUniforms(model.fragmentShader + model.vertexShader);
      for (const uniform of model.uniforms)
        expect(declared.get(uniform.name), uniform.name).toEqual({ type: uniform.type, count: uniform.count ?? 1 });
      const own = [...declared.keys()].filter((n) => !PACKAGE_UNIFORMS.has(n));
      expect(own.sort()).toEqual(model.uniforms.map((u) => u.name).sort());
    },
  );
});

// Varyings of a fragment at eye-space `position` with normal `normal` (the layout of eye.vert.glsl).
const varyings = (position: Vec, normal: Vec) => new Float64Array([...position, ...normal]);
const white = [1, 1, 1] as const;
const gold = MATERIAL_PRESETS.gold;
const values = (model: ExampleModel) => Object.fromEntries(model.uniforms.map((u) => [u.name, u.value]));
const close = (actual: number[], expected: number[]) =>
  actual.forEach((v, i) => expect(v, `channel ${i}`).toBeCloseTo(expected[i] as number, 9));

describe('the example references, by hand', () => {
  // A fragment at (0, 0, −2) facing the camera (+z); a light straight in front, on the axis, at eye (0, 0, 2).
  const P = [0, 0, -2];
  const N = [0, 0, 1];
  const onAxis = { material: gold, lightColor: white, lightEye: [0, 0, 2] };

  it('toon: N·L = 1 gives the top band plus the whole highlight; N·L = 0.3 with 4 bands gives 2/4', async () => {
    const toon = await load('toon');
    const u = { ...onAxis, uBands: 4 };
    close(
      toon.reference.fragment(varyings(P, N), N, u),
      [0, 1, 2].map((c) => Math.min(1, gold.ambient[c]! + gold.diffuse[c]! + gold.specular[c]!)),
    );
    // A normal tilted so that N·L = 0.3 exactly, light along +z: N = (√(1 − 0.09), 0, 0.3). R·V < 0.5^(1/s): no highlight.
    const tilted = [Math.sqrt(1 - 0.09), 0, 0.3];
    close(
      toon.reference.fragment(varyings(P, tilted), tilted, u),
      [0, 1, 2].map((c) => gold.ambient[c]! + gold.diffuse[c]! * 0.5),
    );
    // The mistake (floor) gives 1/4 there.
    close(
      toon.mistakes[0]!.reference.fragment(varyings(P, tilted), tilted, u),
      [0, 1, 2].map((c) => gold.ambient[c]! + gold.diffuse[c]! * 0.25),
    );
  });

  it('two lights: one light 2 units straight ahead (k = 0.5 → 1/3), the other behind the surface (nothing)', async () => {
    const model = await load('two-lights');
    // World (0, 0, 1) is eye (0, 0, −2): the fragment at world (0, 0, 1); light 0 at world (0, 0, 3), light 1 behind.
    const u = {
      ...onAxis,
      uPointLights: [
        [0, 0, 3],
        [0, 0, -4],
      ],
      uPointColors: [
        [0.9, 0.6, 0.3],
        [1, 1, 1],
      ],
      uAttenuation: 0.5,
    };
    const light = [0.9, 0.6, 0.3].map((c) => c / (1 + 0.5 * 4));
    close(
      model.reference.fragment(varyings(P, N), N, u),
      [0, 1, 2].map((c) => Math.min(1, gold.ambient[c]! + light[c]! * (gold.diffuse[c]! + gold.specular[c]!))),
    );
    expect(values(model).uAttenuation).toBeGreaterThan(0);
  });

  it('spotlight: full on its axis, ambient only outside its cone, the smoothstep halfway in its soft edge', async () => {
    const model = await load('spotlight');
    const lit = (direction: Vec) =>
      model.reference.fragment(varyings(P, N), N, {
        ...onAxis,
        uSpotDirection: direction,
        uSpotAngle: 10,
        uSpotSoftness: 4,
      });
    close(
      lit([0, 0, -1]),
      [0, 1, 2].map((c) => Math.min(1, gold.ambient[c]! + gold.diffuse[c]! + gold.specular[c]!)),
    );
    const off = (degrees: number) => [Math.sin((degrees * Math.PI) / 180), 0, -Math.cos((degrees * Math.PI) / 180)];
    close(lit(off(11)), [...gold.ambient]);
    // At 8°, halfway between cos 10° and cos 6° in cosine: t, then t²(3 − 2t).
    const cos = (d: number) => Math.cos((d * Math.PI) / 180);
    const t = (cos(8) - cos(10)) / (cos(6) - cos(10));
    const spot = t * t * (3 - 2 * t);
    close(
      lit(off(8)),
      [0, 1, 2].map((c) => Math.min(1, gold.ambient[c]! + spot * (gold.diffuse[c]! + gold.specular[c]!))),
    );
  });

  it('Cook-Torrance: with N = L = V, D = 1 / (π α²), F = F0, G = 1, so the specular term is F0 / (4π α²)', async () => {
    const model = await load('cook-torrance');
    const material = { ...gold, specular: [0.01, 0.02, 0.03] };
    const u = { ...onAxis, material, uRoughness: 0.5, uF0: 0.2 };
    const a2 = 0.5 ** 4;
    const k = 1.5 ** 2 / 8;
    const G = (1 / (1 * (1 - k) + k)) ** 2;
    const specular = ((1 / (Math.PI * a2)) * 0.2 * G) / 4;
    close(
      model.reference.fragment(varyings(P, N), N, u),
      [0, 1, 2].map((c) => Math.min(1, material.ambient[c]! + material.diffuse[c]! + material.specular[c]! * specular)),
    );
  });
});
