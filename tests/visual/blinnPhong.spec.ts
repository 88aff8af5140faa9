// Proves the Blinn-Phong model added through the model registry: the GPU draws it as the reference renderer does on a
// seeded random draw of sizes (odd, fractional CSS sizes, device pixel ratio 2), lights, materials, rotations and
// meshes (mean ≤ 1 level, ≤ 0.5 % of compared pixels more than 2 levels off); its centre pixel on the sphere is the
// equation worked by hand here, and differs from Phong's as the equation says; and the element, embed.html and the
// panel take it. It does not judge silhouettes (the mask leaves them out) nor antialiasing (off).
import type { Browser, Page } from '@playwright/test';
import { MATERIAL_PRESET_NAMES } from '../../packages/shading-viewports/src/core/materialPresets';
import { loadMesh } from '../../packages/shading-viewports/src/mesh/loadMesh';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference';
import { compareWithReference, readViewportPixels } from '../../packages/shading-viewports/src/testing';
import { seededRandom } from '../oracles/seededRandom';
import { EMBED_URL, HARNESS_URL, expect, test } from './support';

const MODELS = ['phong', 'blinn-phong'] as const;
// Chosen once, before the first run; not changed after seeing results.
const SEED = 20261218;
const CASES = 6;
const MESHES = ['sphere', 'torus', 'cylinder', 'sphere-low'] as const;

async function harnessPage(browser: Browser, dpr: number): Promise<Page> {
  const context = await browser.newContext({ deviceScaleFactor: dpr, viewport: { width: 1400, height: 700 } });
  const page = await context.newPage();
  await page.goto(HARNESS_URL);
  await page.waitForFunction(() => typeof window.harness?.render === 'function');
  return page;
}

async function render(
  page: Page,
  mesh: string,
  css: { width: number; height: number },
  props: Record<string, unknown>,
) {
  await page.evaluate(
    ({ mesh, css, props }) =>
      window.harness.render([
        {
          id: 'a',
          width: 2 * css.width + 2,
          height: css.height,
          props: { mesh, models: ['phong', 'blinn-phong'], antialias: false, controls: false, ...props },
        },
      ]),
    { mesh, css, props },
  );
  await expect(page.locator('#a [data-shading-viewports]')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
}

test('Blinn-Phong: the GPU agrees with the reference on a seeded random draw of sizes, lights, materials and rotations', async ({
  browser,
}) => {
  test.setTimeout(300_000);
  const random = seededRandom(SEED);
  const between = (a: number, b: number) => a + (b - a) * random();
  const pages = new Map<number, Page>();
  const rows: string[] = [];
  // The control: the Blinn-Phong picture against the Phong reference, which the comparison must tell apart.
  const crossMeans: number[] = [];
  for (let index = 0; index < CASES; index++) {
    const [u, v] = [between(-1, 1), between(0, 2 * Math.PI)];
    const r = between(2.5, 8);
    const s = Math.sqrt(1 - u * u);
    const light = {
      position: [r * s * Math.cos(v), r * s * Math.sin(v), r * u] as [number, number, number],
      color: `rgb(${[0, 1, 2].map(() => Math.round(between(140, 255))).join(', ')})`,
    };
    const material =
      random() < 0.5
        ? MATERIAL_PRESET_NAMES[Math.floor(random() * MATERIAL_PRESET_NAMES.length)]
        : { ambient: '#101010', diffuse: '#7a5a40', specular: '#e0e0e0', shininess: Math.round(between(2, 96)) };
    const [a, b, c] = [random(), random(), random()];
    const rotation: [number, number, number, number] = [
      Math.sqrt(1 - a) * Math.sin(2 * Math.PI * b),
      Math.sqrt(1 - a) * Math.cos(2 * Math.PI * b),
      Math.sqrt(a) * Math.sin(2 * Math.PI * c),
      Math.sqrt(a) * Math.cos(2 * Math.PI * c),
    ];
    const mesh = MESHES[Math.floor(random() * MESHES.length)]!;
    const dpr = index % 3 === 2 ? 2 : 1;
    // Odd pixel counts, at least 160 CSS px wide (the side-by-side width), a quarter pixel that the floor takes away.
    const pixels = {
      width: Math.max(2 * Math.floor(between(80, 250)) + 1, 160 * dpr + 1),
      height: 2 * Math.floor(between(80, 250)) + 1,
    };
    if (!pages.has(dpr)) pages.set(dpr, await harnessPage(browser, dpr));
    const page = pages.get(dpr)!;
    const props = { light, material, rotation };
    await render(
      page,
      mesh,
      { width: pixels.width / dpr + 0.25 / dpr, height: pixels.height / dpr + 0.25 / dpr },
      props,
    );
    const geometry = await loadMesh(mesh);
    for (const model of MODELS) {
      const gpu = await readViewportPixels(page, model, '#a');
      expect([gpu.width, gpu.height]).toEqual([pixels.width, pixels.height]);
      const frame = renderReferenceFrame({
        geometry,
        model,
        width: gpu.width,
        height: gpu.height,
        ...props,
      } as Parameters<typeof renderReferenceFrame>[0]);
      const result = compareWithReference(gpu, frame, { minComparedFraction: 0 });
      rows.push(
        `${index} ${mesh.padEnd(10)} ${`${pixels.width}x${pixels.height}@${dpr}`.padEnd(12)} ${model.padEnd(11)} mean ${result.meanError.toFixed(3)} off ${(100 * result.offFraction).toFixed(2)} % of ${result.compared}`,
      );
      expect.soft(result.compared, `case ${index} ${model}: pixels compared`).toBeGreaterThan(2000);
      expect
        .soft(
          result.passed,
          `case ${index} (${mesh}, ${pixels.width}x${pixels.height} at ${dpr}) ${model}: ${result.failures.join('; ')}`,
        )
        .toBe(true);
      if (model === 'blinn-phong') {
        const phongFrame = renderReferenceFrame({
          geometry,
          model: 'phong',
          width: gpu.width,
          height: gpu.height,
          ...props,
        } as Parameters<typeof renderReferenceFrame>[0]);
        const cross = compareWithReference(gpu, phongFrame, { minComparedFraction: 0 });
        crossMeans.push(cross.meanError);
        rows.push(
          `  (against the Phong reference: mean ${cross.meanError.toFixed(3)}, off ${(100 * cross.offFraction).toFixed(2)} %)`,
        );
      }
    }
  }
  console.log([`seed ${SEED}:`, ...rows].join('\n'));
  expect(Math.max(...crossMeans), 'the Blinn-Phong picture is told apart from the Phong reference').toBeGreaterThan(1);
});

test("Blinn-Phong's centre pixel on the sphere is the equation, worked by hand, and Phong's is not", async ({
  browser,
}) => {
  const page = await harnessPage(browser, 1);
  // The sphere's vertex (0, 0, 1) faces the camera at (0, 0, 3): at the centre of a 301-pixel canvas the eye-space
  // point is P = (0, 0, −2) with N = (0, 0, 1). The light at world (0, 4, 2) is (0, 4, −1) in eye space.
  //   L = normalize((0, 4, 1)) = (0, 4, 1) / √17,  N·L = 1/√17 = 0.242536
  //   V = (0, 0, 1);  H = normalize(L + V) = (0, 4/√17, 1/√17 + 1) / |…|,  N·H = (1/√17 + 1) / √((4/√17)² + (1/√17 + 1)²)
  //   R = 2(N·L)N − L = (0, −4/√17, 1/√17),  R·V = 1/√17
  // With ka = 0.1, kd = 0.5, ks = 1, shininess 8 and a white light:
  //   Blinn-Phong = 0.1 + 0.5·N·L + (N·H)^8,  Phong = 0.1 + 0.5·N·L + (R·V)^8.
  const nl = 1 / Math.sqrt(17);
  const nh = (nl + 1) / Math.sqrt(16 / 17 + (nl + 1) ** 2);
  const blinn = Math.round(255 * (0.1 + 0.5 * nl + nh ** 8));
  const phong = Math.round(255 * (0.1 + 0.5 * nl + nl ** 8));
  expect(blinn).toBe(94);
  expect(phong).toBe(56);
  await render(
    page,
    'sphere',
    { width: 301, height: 301 },
    {
      light: { position: [0, 4, 2] },
      material: { ambient: [0.1, 0.1, 0.1], diffuse: [0.5, 0.5, 0.5], specular: [1, 1, 1], shininess: 8 },
    },
  );
  const centre = async (model: 'phong' | 'blinn-phong') => {
    const picture = await readViewportPixels(page, model, '#a');
    const i = 4 * (150 * picture.width + 150);
    return [picture.data[i], picture.data[i + 1], picture.data[i + 2]].map(Number);
  };
  for (const channel of await centre('blinn-phong'))
    expect(Math.abs(channel - blinn), `Blinn-Phong centre ${channel}, the equation ${blinn}`).toBeLessThanOrEqual(1);
  for (const channel of await centre('phong'))
    expect(Math.abs(channel - phong), `Phong centre ${channel}, the equation ${phong}`).toBeLessThanOrEqual(1);
});

test('the element, embed.html and the panel take blinn-phong as a model', async ({ page }) => {
  await page.goto(`${EMBED_URL}/dist/embed.html?mesh=sphere-low&models=phong,blinn-phong&light=2,3,4`);
  const root = page.locator('[data-shading-viewports]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  await expect(root.locator('[data-shading]')).toHaveCount(2);
  await expect(root.locator('[data-shading="blinn-phong"] canvas')).toHaveAttribute(
    'aria-label',
    /Blinn-Phong shading/,
  );
  // The element's property, and the embed code of the figure as it is, keep the model.
  const code = await page.evaluate(async () => {
    const figure = document.querySelector('shading-viewports') as unknown as HTMLElement & {
      embedCode(): { html: string };
    };
    return { models: figure.getAttribute('models'), html: figure.embedCode().html };
  });
  expect(code.models).toBe('phong,blinn-phong');
  expect(code.html).toContain('models="phong,blinn-phong"');
  // Its debug views have their own folder in the panel.
  await expect(page.getByText('debug blinn-phong', { exact: true })).toHaveCount(1);
});
