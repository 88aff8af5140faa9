// Proves that a model made by defineShadingModel draws in a real browser as the built-ins do: given as an object to
// the component and by its registered name to the element, its own uniforms set by the `uniforms` prop and attribute
// and by its leva control (the picture moves), its picture equal to its reference within the built-ins' tolerances,
// and a declared uniform its GLSL lacks (or declares in another type) a SHADER_BINDING error naming it, in that
// viewport only. It does not test the lab or the grader with such a model.
import type { Page } from '@playwright/test';
import { compareWithReference, readViewportPixels } from 'shading-viewports/testing';
import {
  defineShadingModel,
  registerShadingModel,
} from '../../packages/shading-viewports/src/models/defineShadingModel';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference/renderReferenceFrame';
import { TOON_DEFINITION } from '../fixtures/models/toonModel';
import { TEST_GEOMETRIES } from './harness/src/testGeometries';
import { expect, HARNESS_URL, test } from './support';

/** The pixels of two same-sized pictures whose channels differ by more than `tolerance` levels. */
function countDifferent(a: { data: ArrayLike<number> }, b: { data: ArrayLike<number> }, tolerance: number): number {
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4)
    if ([0, 1, 2].some((c) => Math.abs((a.data[i + c] as number) - (b.data[i + c] as number)) > tolerance)) n++;
  return n;
}

registerShadingModel(defineShadingModel(TOON_DEFINITION));

const SIZE = 320;
const LIGHT = { position: [3, 4, 5] as [number, number, number], color: '#ffffff' };
const BASE = { antialias: false, controls: false, light: LIGHT, material: 'gold' };

interface Instance {
  id: string;
  models: string[];
  props?: Record<string, unknown>;
  element?: Record<string, string>;
  width?: number;
}

async function open(page: Page, instances: Instance[]) {
  await page.goto(`${HARNESS_URL}/models.html`);
  await page.waitForFunction(() => typeof window.modelsPage?.render === 'function');
  await page.evaluate((list) => window.modelsPage.render(list), instances);
}

function reference(uniforms?: Record<string, number | number[]>, size = SIZE) {
  return renderReferenceFrame({
    geometry: TEST_GEOMETRIES.sphere(),
    model: 'toon',
    light: LIGHT,
    material: 'gold',
    width: size,
    height: size,
    ...(uniforms && { uniforms: { toon: uniforms } }),
  });
}

function expectClose(
  what: string,
  pixels: Awaited<ReturnType<typeof readViewportPixels>>,
  frame: ReturnType<typeof reference>,
) {
  const result = compareWithReference(pixels, frame);
  console.log(
    `${what}: mean ${result.meanError.toFixed(3)}, off ${(100 * result.offFraction).toFixed(3)} %, max ${result.worstError}, ${result.compared} px`,
  );
  expect(result.failures, what).toEqual([]);
  expect(result.passed).toBe(true);
}

test('a toon model given to the component draws its reference, with its uniforms from the prop', async ({ page }) => {
  await open(page, [
    { id: 'a', models: ['flat', 'toon'], props: BASE },
    {
      id: 'b',
      models: ['toon', 'phong'],
      props: { ...BASE, uniforms: { toon: { uBands: 2, uTint: [1, 0.5, 0.25] } } },
    },
  ]);
  const declared = await readViewportPixels(page, 'toon', '#a');
  expectClose('toon, declared uniforms', declared, reference());
  const set = await readViewportPixels(page, 'toon', '#b');
  expectClose('toon, uBands 2 and a tint', set, reference({ uBands: 2, uTint: [1, 0.5, 0.25] }));
  expect(countDifferent(declared, set, 2)).toBeGreaterThan(1000);
  // The built-in viewports beside it are untouched.
  const phong = await readViewportPixels(page, 'phong', '#b');
  const phongReference = renderReferenceFrame({
    geometry: TEST_GEOMETRIES.sphere(),
    model: 'phong',
    light: LIGHT,
    material: 'gold',
    width: SIZE,
    height: SIZE,
  });
  expect(compareWithReference(phong, phongReference).passed).toBe(true);
  expect(await page.evaluate(() => window.modelsPage.events.filter((e) => e.type === 'error'))).toEqual([]);
});

test('the element draws a registered model by name, its uniforms from the attribute', async ({ page }) => {
  await open(page, [
    {
      id: 'e',
      models: ['toon'],
      element: { antialias: 'false', controls: 'false', uniforms: 'toon.uBands=3' },
      width: 320,
    },
    {
      id: 'f',
      models: ['toon'],
      element: { antialias: 'false', controls: 'false', uniforms: 'toon.uBands=6' },
      width: 320,
    },
  ]);
  const three = await readViewportPixels(page, 'toon', '#e shading-viewports');
  const six = await readViewportPixels(page, 'toon', '#f shading-viewports');
  expect(countDifferent(three, six, 2)).toBeGreaterThan(1000);
  await expect(page.locator('#e shading-viewports')).toHaveAttribute('uniforms', 'toon.uBands=3');
});

test("the model's leva control moves its picture", async ({ page }) => {
  await open(page, [{ id: 'a', models: ['toon'], props: { ...BASE, controls: true }, width: 900 }]);
  const before = await readViewportPixels(page, 'toon', '#a');
  await page.locator('#a').getByRole('button', { name: 'Toon uniforms' }).click();
  const bands = page.locator('#a').getByLabel('Toon: bands', { exact: true });
  await expect(bands).toHaveValue('4');
  await bands.fill('2');
  await bands.press('Enter');
  await expect(bands).toHaveValue('2');
  const after = await readViewportPixels(page, 'toon', '#a');
  expect(countDifferent(before, after, 2)).toBeGreaterThan(1000);
  expectClose('toon after the slider', after, reference({ uBands: 2 }, after.width));
});

test('a declared uniform the GLSL lacks, or declares in another type, is SHADER_BINDING in that viewport, named', async ({
  page,
}) => {
  await open(page, [
    { id: 'm', models: ['phong', 'toon-missing'], props: BASE },
    { id: 't', models: ['phong', 'toon-mistyped'], props: BASE },
  ]);
  await expect(page.locator('#m [data-shading="toon-missing"]')).toContainText(/uOutline/);
  await expect(page.locator('#t [data-shading="toon-mistyped"]')).toContainText(/uBands/);
  const errors = await page.evaluate(() => window.modelsPage.events.filter((e) => e.type === 'error'));
  expect(errors.map((e) => [e.id, e.code])).toEqual([
    ['m', 'SHADER_BINDING'],
    ['t', 'SHADER_BINDING'],
  ]);
  expect(errors[0]?.message).toMatch(
    /Toon missing declares the uniform float uOutline, which its GLSL does not declare/,
  );
  expect(errors[1]?.message).toMatch(/uniform float uBands: Toon mistyped declares it as int uBands/);
  // The other viewport draws.
  const phong = await readViewportPixels(page, 'phong', '#m');
  expect(phong.width).toBe(SIZE);
});
