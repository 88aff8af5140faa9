// Proves the lab's inspector from outside: in dist/lab.html, on seeded random scenes (odd, non-square sizes, random
// light, light colour, material, turn and zoom), `lab.inspect(model, x, y)` at seeded pixels of the teapot gives N·L,
// R·V, the ambient, diffuse and specular terms, and for Gouraud the corners' colours and the barycentric weights (the
// slides' area ratios and the perspective-correct ones), equal to the oracle of tests/oracles/pixelOracle.ts computed
// here in Node from the course's definitions; the panel shows the same pixel. It does not check the student's colour
// (lab.spec.ts does).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { Vector4 } from 'three';
import { parseColor } from '../../packages/shading-viewports/src/core/parseColor';
import { DEFAULT_LAB_STATE } from '../../packages/shading-viewports/src/lab/state/defaultLabState';
import type { PixelInspection } from '../../packages/shading-viewports/src/lab/inspect/PixelInspection';
import type { LabState } from '../../packages/shading-viewports/src/lab/state/LabState';
import { encodeLabState } from '../../packages/shading-viewports/src/lab/handIn/share/labLink';
import { loadMesh } from '../../packages/shading-viewports/src/mesh/loadMesh';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference';
import { pixelOracle, type Scene } from '../oracles/pixelOracle';
import { seededRandom } from '../oracles/seededRandom';
import { EMBED_URL, expect, test } from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;
const hex = (random: () => number, lo: number, hi: number) =>
  `#${[0, 1, 2]
    .map(() =>
      Math.round(255 * (lo + random() * (hi - lo)))
        .toString(16)
        .padStart(2, '0'),
    )
    .join('')}`;

/** A seeded lab scene and the same scene as the oracle reads it. */
function randomScene(random: () => number) {
  const q = new Vector4(random() - 0.5, random() - 0.5, random() - 0.5, random() - 0.5).normalize();
  const width = 2 * Math.floor(100 + random() * 60) + 1;
  const height = width + 2 * Math.floor(5 + random() * 20) * (random() < 0.5 ? -1 : 1) + 1;
  const lab: LabState['scene'] = {
    mesh: 'teapot',
    light: { position: [(random() - 0.5) * 10, (random() - 0.5) * 10, 2 + random() * 6], color: hex(random, 0.5, 1) },
    material: {
      ambient: hex(random, 0, 0.2),
      diffuse: hex(random, 0.2, 0.9),
      specular: hex(random, 0.2, 1),
      shininess: 4 + Math.round(random() * 80),
    },
    zoom: 1.3 + random() * 0.5,
    rotation: [q.x, q.y, q.z, q.w],
    width,
    height,
  };
  const material = lab.material as { ambient: string; diffuse: string; specular: string; shininess: number };
  const oracle: Scene = {
    width,
    height,
    light: lab.light.position,
    lightColor: parseColor(lab.light.color)!,
    material: {
      ambient: parseColor(material.ambient)!,
      diffuse: parseColor(material.diffuse)!,
      specular: parseColor(material.specular)!,
      shininess: material.shininess,
    },
    rotation: lab.rotation,
    zoom: lab.zoom,
    scale: [1, 1, 1],
    subpixelBits: 4,
    interpolation: 'perspective',
  };
  return { lab, oracle };
}

const close = (got: readonly number[], want: readonly number[], tolerance: number, what: string) =>
  got.forEach((g, i) =>
    expect(Math.abs(g - want[i]!), `${what}[${i}]: ${g} vs ${want[i]}`).toBeLessThanOrEqual(tolerance),
  );

test('lab.inspect(model, x, y): N·L, the terms and the barycentrics at seeded pixels equal the slides’ computation', async ({
  page,
}) => {
  test.setTimeout(180_000);
  const random = seededRandom(0x1ab);
  // The built-in teapot is the course file; read here as its JSON (the package's dynamic import of it is a bundler's).
  const teapot = await loadMesh(
    JSON.parse(readFileSync('packages/shading-viewports/src/mesh/primitives/teapot.json', 'utf8')),
  );
  const index = teapot.getIndex()!;
  let checked = 0;
  for (let round = 0; round < 2; round++) {
    const { lab, oracle } = randomScene(random);
    const state: LabState = structuredClone({ ...DEFAULT_LAB_STATE, scene: lab }) as LabState;
    // The student's programs do not matter to the inspector's reference values; the course's correct ones are used.
    for (const model of MODELS) {
      const read = (stage: string) =>
        readFileSync(join('tests/fixtures/submissions/own-es300', `${model}.${stage}.glsl`), 'utf8');
      state.sources[model] = { vertexShader: read('vert'), fragmentShader: read('frag') };
    }
    state.bindings = (
      JSON.parse(readFileSync('tests/fixtures/submissions/grading.config.json', 'utf8')) as {
        bindings: LabState['bindings'];
      }
    ).bindings;
    // A new document each round (a change of the hash alone does not load the page again).
    await page.goto('about:blank');
    await page.goto(`${EMBED_URL}/dist/lab.html#s=${await encodeLabState(state)}`);
    await page.waitForFunction(
      () =>
        [...document.querySelectorAll('[data-lab-verdict]')].filter((e) => e.getAttribute('data-lab-status') === 'ok')
          .length === 3,
      null,
      { timeout: 60_000 },
    );
    // The course's correct programs pass in this scene too.
    const verdicts = await page.evaluate(() =>
      [...document.querySelectorAll('[data-lab-model]')].map(
        (e) =>
          `${e.getAttribute('data-lab-model')}: ${e.querySelector('[data-lab-verdict]')!.getAttribute('data-lab-verdict')} ${e.querySelector('[data-lab-numbers]')!.textContent}`,
      ),
    );
    expect(
      verdicts.every((v) => / pass /.test(v)),
      verdicts.join('\n'),
    ).toBe(true);

    for (const model of MODELS) {
      // Which pixels show the mesh: the reference of the same scene, drawn here.
      const frame = renderReferenceFrame({
        geometry: teapot,
        model,
        width: lab.width,
        height: lab.height,
        light: lab.light,
        material: lab.material as never,
        zoom: lab.zoom,
        rotation: lab.rotation,
      });
      const covered = [...frame.triangle.keys()].filter((p) => frame.triangle[p]! >= 0);
      for (let n = 0; n < 6; n++) {
        const pixel = covered[Math.floor(random() * covered.length)]!;
        const x = pixel % lab.width;
        const y = Math.floor(pixel / lab.width);
        const where = `round ${round} ${model} (${x}, ${y}) of ${lab.width}x${lab.height}`;
        const got = await page.evaluate(
          ({ model, x, y }) =>
            (
              document.querySelector('shading-lab') as HTMLElement & {
                inspect(m: string, x: number, y: number): { pixel: PixelInspection } | null;
              }
            ).inspect(model, x, y),
          { model, x, y },
        );
        expect(got, where).not.toBeNull();
        const inspected = got!.pixel;
        const t = inspected.triangle;
        expect(t, where).toBe(frame.triangle[pixel]);
        const corners = [index.getX(3 * t), index.getX(3 * t + 1), index.getX(3 * t + 2)];
        expect([...inspected.vertexIndices]).toEqual(corners);
        const o = pixelOracle(teapot, oracle, model, corners, x, y);
        close(inspected.weights.areaRatios!, o.areaRatios, 1e-6, `${where} α β γ`);
        close(inspected.weights.perspective, o.perspective, 1e-6, `${where} α′ β′ γ′`);
        if (model === 'gouraud') {
          inspected.vertices.forEach((v, k) => close(v.lighting!.color, o.vertexColors![k]!, 1e-5, `${where} c${k}`));
          close(inspected.blendedVertexColor!, o.color, 1e-5, `${where} c = Σ α′cᵢ`);
        } else {
          expect(Math.abs(inspected.lighting!.NdotL - o.terms!.NdotL), `${where} N·L`).toBeLessThanOrEqual(1e-5);
          expect(Math.abs(inspected.lighting!.RdotV! - o.terms!.highlightBase), `${where} R·V`).toBeLessThanOrEqual(
            1e-5,
          );
          close(inspected.lighting!.ambient, o.terms!.ambient, 1e-5, `${where} ambient`);
          close(inspected.lighting!.diffuse, o.terms!.diffuse, 1e-5, `${where} diffuse`);
          close(inspected.lighting!.specular, o.terms!.specular, 1e-5, `${where} specular`);
        }
        checked++;
      }
    }
    // The panel: a hover over the Phong reference shows that pixel's values.
    await page.locator('[data-lab-model="phong"] [data-lab-picture="reference"] .sv-lab-pointer').hover();
    await expect(page.locator('[data-lab-inspector]')).toContainText('N·L');
    await expect(page.locator('[data-lab-inspector]')).toContainText('specular');
  }
  expect(checked).toBe(36);
});
