// Proves the four example models of examples/models/ draw on the GPU what their JavaScript references draw: each model
// loaded by URL on a plain page (the standalone bundle, its module and GLSL next to it), drawn alone by the element on
// a seeded random draw of scenes (odd and non-square sizes, lights, materials, rotations, meshes and the model's own
// uniform values within their ranges) and as it ships (its declared values, the default scene), each within the
// built-ins' limits (mean <= 1 level, <= 0.5 % of the compared pixels more than 2 levels off). It does not judge
// silhouettes (the mask leaves them out) nor antialiasing (off).
import { readFileSync } from 'node:fs';
import type { BufferGeometry } from 'three';
import { MATERIAL_PRESET_NAMES } from '../../packages/shading-viewports/src/core/materialPresets';
import { loadMesh } from '../../packages/shading-viewports/src/mesh/loadMesh';
import { parseCourseMesh } from '../../packages/shading-viewports/src/mesh/formats/courseJson/parseCourseMesh';
import {
  defineShadingModel,
  registerShadingModel,
} from '../../packages/shading-viewports/src/models/defineShadingModel';
import type { ShadingModelDefinition } from '../../packages/shading-viewports/src/models/ModelDefinition';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference';
import { compareWithReference, readViewportPixels } from '../../packages/shading-viewports/src/testing';
import { seededRandom } from '../oracles/seededRandom';
import { EMBED_URL, expect, test } from './support';

const NAMES = ['toon', 'two-lights', 'spotlight', 'cook-torrance'] as const;
// Chosen once, before the first run; not changed after seeing results.
const SEED = 20261225;
const CASES_PER_MODEL = 3;
const MESHES = ['teapot', 'sphere', 'torus'] as const;

interface Uniform {
  name: string;
  type: string;
  value: number | number[] | number[][];
  min?: number;
  max?: number;
  step?: number;
  color?: boolean;
  count?: number;
}

const modules = new Map<string, { uniforms: Uniform[] }>();
/** The name an example's model has in this worker's registry, for its reference. */
const inNode = (name: string) => `example-${name}`;
/** The example's module, imported in Node as the CLI imports it, its model registered here for the reference. */
async function example(name: string) {
  if (!modules.has(name)) {
    const definition = (await import(`../../examples/models/${name}.mjs`)).default as ShadingModelDefinition<object>;
    // Registered in this worker under a name of its own: another spec run by the same worker may have registered a
    // model of the example's name (tests/fixtures/models/toonModel.ts is "toon" too), and a name is taken once.
    registerShadingModel(defineShadingModel({ ...definition, name: inNode(name) }));
    modules.set(name, definition as unknown as { uniforms: Uniform[] });
  }
  return modules.get(name)!;
}

/** A random value of `uniform` in its range, on its step (colours in [0, 1]). */
function drawUniform(uniform: Uniform, between: (a: number, b: number) => number) {
  const one = () => {
    const lo = uniform.color ? 0 : (uniform.min ?? 0);
    const hi = uniform.color ? 1 : (uniform.max ?? 1);
    const x = between(lo, hi);
    return uniform.step ? Math.min(hi, Math.max(lo, Math.round(x / uniform.step) * uniform.step)) : x;
  };
  const scalar = () => (uniform.type === 'vec3' ? [one(), one(), one()] : one());
  return uniform.count ? Array.from({ length: uniform.count }, scalar) : scalar();
}

interface Case {
  name: (typeof NAMES)[number];
  index: number;
  mesh: (typeof MESHES)[number];
  width: number;
  height: number;
  props: Record<string, unknown>;
}

async function drawCases(): Promise<Case[]> {
  const random = seededRandom(SEED);
  const between = (a: number, b: number) => a + (b - a) * random();
  const cases: Case[] = [];
  for (const name of NAMES) {
    const model = await example(name);
    for (let index = 0; index < CASES_PER_MODEL; index++) {
      const [u, v] = [between(-0.2, 1), between(0, 2 * Math.PI)];
      const r = between(3, 7);
      const s = Math.sqrt(1 - u * u);
      const [a, b, c] = [random(), random(), random()];
      // Odd sizes, never square.
      const width = 2 * Math.round(between(80, 160)) + 1;
      const height = width + 2 * Math.round(between(5, 40)) * (random() < 0.5 ? 1 : -1);
      const own = Object.fromEntries(model.uniforms.map((uniform) => [uniform.name, drawUniform(uniform, between)]));
      cases.push({
        name,
        index,
        mesh: MESHES[Math.floor(random() * MESHES.length)]!,
        width,
        height,
        props: {
          // The spotlight's light stays in front, so that its cone meets the mesh.
          light: {
            position: [r * s * Math.cos(v), r * s * Math.sin(v), r * Math.abs(u) + 1],
            color: `rgb(${[0, 1, 2].map(() => Math.round(between(150, 255))).join(', ')})`,
          },
          material: MATERIAL_PRESET_NAMES[Math.floor(random() * MATERIAL_PRESET_NAMES.length)],
          rotation: [
            Math.sqrt(1 - a) * Math.sin(2 * Math.PI * b),
            Math.sqrt(1 - a) * Math.cos(2 * Math.PI * b),
            Math.sqrt(a) * Math.sin(2 * Math.PI * c),
            Math.sqrt(a) * Math.cos(2 * Math.PI * c),
          ],
          uniforms: { [name]: own },
        },
      });
    }
  }
  // And each model as it ships: its uniforms' declared values under the default light, material and view.
  for (const name of NAMES)
    cases.push({ name, index: CASES_PER_MODEL, mesh: 'sphere', width: 161, height: 123, props: {} });
  return cases;
}

const geometries = new Map<string, Promise<BufferGeometry>>();
function geometryOf(mesh: Case['mesh']): Promise<BufferGeometry> {
  if (!geometries.has(mesh))
    geometries.set(
      mesh,
      mesh === 'teapot'
        ? Promise.resolve(
            parseCourseMesh(
              JSON.parse(readFileSync('packages/shading-viewports/src/mesh/primitives/teapot.json', 'utf8')),
            ),
          )
        : loadMesh(mesh),
    );
  return geometries.get(mesh)!;
}

test('each example model on the GPU equals its reference on seeded random scenes', async ({ page }) => {
  test.setTimeout(600_000);
  await page.goto(`${EMBED_URL}/models.html`);
  await page.waitForFunction(() => (window as unknown as { modelsReady?: boolean }).modelsReady === true);
  const rows: string[] = [];
  for (const c of await drawCases()) {
    await page.evaluate(
      ({ c }) =>
        (window as unknown as { showModel(name: string, props: object): Promise<void> }).showModel(c.name, {
          mesh: c.mesh,
          ...c.props,
          style: `display: block; width: ${c.width + 0.25}px; height: ${c.height + 0.25}px`,
        }),
      { c },
    );
    await expect(page.locator('#figure [data-shading-viewports]')).toHaveAttribute('data-ready', 'true', {
      timeout: 60_000,
    });
    const pixels = await readViewportPixels(page, c.name, '#figure');
    expect([pixels.width, pixels.height], `${c.name} ${c.index}: the canvas's pixels`).toEqual([c.width, c.height]);
    const ownUniforms = (c.props.uniforms as Record<string, unknown> | undefined)?.[c.name];
    const frame = renderReferenceFrame({
      geometry: await geometryOf(c.mesh),
      model: inNode(c.name),
      width: pixels.width,
      height: pixels.height,
      ...c.props,
      uniforms: ownUniforms === undefined ? undefined : { [inNode(c.name)]: ownUniforms },
    } as Parameters<typeof renderReferenceFrame>[0]);
    const result = compareWithReference(pixels, frame);
    rows.push(
      `${c.name.padEnd(14)} ${c.index} ${c.mesh.padEnd(7)} ${`${c.width}x${c.height}`.padEnd(8)} mean ${result.meanError.toFixed(3)} off ${(100 * result.offFraction).toFixed(3)} % worst ${result.worstError} of ${result.compared} px ${JSON.stringify((c.props.uniforms as Record<string, unknown> | undefined)?.[c.name] ?? 'declared values')}`,
    );
    expect.soft(result.compared, `${c.name} ${c.index}: pixels compared`).toBeGreaterThan(2000);
    expect.soft(result.passed, `${c.name} ${c.index}: ${result.failures.join('; ')}`).toBe(true);
  }
  console.log(rows.join('\n'));
});
