// Proves the `data-ready` contract: "false" in the very commit that changes a visual prop, "true" only once every
// canvas shows the new props (checked on pixels computed from the equation), and `onReady` once per change.
// It does not time how long a frame takes.
import { MATERIAL_PRESETS } from '../../packages/shading-viewports/src/core/materialPresets';
import { expectedPixel } from '../oracles/expectedPixel';
import { TEST_GEOMETRIES } from './harness/src/testGeometries';
import type { HarnessInstance } from './harness/src/harnessTypes';
import {
  canvasOf,
  countDifferent,
  expect,
  harnessEvents,
  instanceRoot,
  openHarness,
  pixelsOf,
  renderInstances,
  rgbAt,
  test,
  waitReady,
} from './support';

const base = (props: Record<string, unknown>): HarnessInstance => ({
  id: 'a',
  geometry: 'sphere',
  width: 964,
  props: { antialias: false, controls: false, ...props },
});

async function centre(page: import('@playwright/test').Page, model: string) {
  const image = await pixelsOf(canvasOf(page, 'a', model));
  return { image, rgb: rgbAt(image, Math.floor(image.width / 2), Math.floor(image.height / 2)) };
}

test('data-ready turns false in the commit of each prop change and true once the new frame is drawn', async ({
  page,
}) => {
  await openHarness(page);
  expect((await renderInstances(page, [base({})])).a).toBe('false');
  await waitReady(page, 'a');
  const readyCount = async () => (await harnessEvents(page)).filter((e) => e.type === 'ready').length;
  expect(await readyCount()).toBe(1);

  const changes: Array<[string, Record<string, unknown>]> = [
    ['light', { light: { position: [-3, 2, 6] } }],
    ['light colour', { light: { position: [-3, 2, 6], color: '#40ff80' } }],
    ['material', { light: { position: [-3, 2, 6], color: '#40ff80' }, material: 'copper' }],
    ['zoom', { light: { position: [-3, 2, 6], color: '#40ff80' }, material: 'copper', zoom: 1.3 }],
    [
      'background',
      { light: { position: [-3, 2, 6], color: '#40ff80' }, material: 'copper', zoom: 1.3, background: '#805533' },
    ],
    [
      'models',
      {
        light: { position: [-3, 2, 6], color: '#40ff80' },
        material: 'copper',
        zoom: 1.3,
        background: '#805533',
        models: ['phong', 'flat'],
      },
    ],
  ];
  let expectedReady = 1;
  for (const [what, props] of changes) {
    const before = await centre(page, 'phong');
    expect((await renderInstances(page, [base(props)])).a, `data-ready right after the ${what} change`).toBe('false');
    await waitReady(page, 'a');
    expectedReady++;
    expect(await readyCount(), `onReady after the ${what} change`).toBe(expectedReady);
    const after = await centre(page, 'phong');
    expect(countDifferent(before.image, after.image, 2), `${what} changed the picture`).toBeGreaterThan(100);
  }

  // The frame that made it ready shows the latest props: centre pixel from the equation, corner = background.
  const { image, rgb } = await centre(page, 'phong');
  const expected = expectedPixel({
    geometry: TEST_GEOMETRIES.sphere(),
    model: 'phong',
    light: [-3, 2, 6],
    lightColor: [0x40 / 255, 1, 0x80 / 255],
    material: MATERIAL_PRESETS.copper,
    width: image.width,
    height: image.height,
    x: Math.floor(image.width / 2),
    y: Math.floor(image.height / 2),
  });
  // zoom changes the projection but not what the centre ray hits on a sphere (same point, same normal).
  expect(Math.max(...rgb.map((c, i) => Math.abs(c - expected!.rgb[i]!)))).toBeLessThanOrEqual(2);
  expect(rgbAt(image, 2, 2), 'background taken as written').toEqual([128, 85, 51]);
  await expect(page.locator('#a [data-shading]')).toHaveCount(2);
  await expect(page.locator('#a [data-shading]').first()).toHaveAttribute('data-shading', 'phong');
});

test('a re-render with the same props keeps it ready and fires no onReady', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [base({ material: 'jade' })]);
  await waitReady(page, 'a');
  const count = (await harnessEvents(page)).length;
  expect((await renderInstances(page, [base({ material: 'jade' })])).a).toBe('true');
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  expect((await harnessEvents(page)).length).toBe(count);
  await expect(instanceRoot(page, 'a')).toHaveAttribute('data-ready', 'true');
});

test('a new mesh is not ready until it is drawn', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [base({})]);
  await waitReady(page, 'a');
  expect((await renderInstances(page, [{ ...base({}), geometry: 'cube' }])).a).toBe('false');
  await waitReady(page, 'a');
  // The cube's front face is flat: every model gives the same colour at the centre.
  const colours = await Promise.all(['flat', 'gouraud', 'phong'].map(async (m) => (await centre(page, m)).rgb));
  for (const c of colours) for (let i = 0; i < 3; i++) expect(Math.abs(c[i]! - colours[0]![i]!)).toBeLessThanOrEqual(1);
});
