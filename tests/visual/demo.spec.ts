// Screenshot baselines of the demo (the course teapot) for each model: they prove "unchanged", and are paired with
// checks that something shaded is drawn and that the models differ. Correctness of pixels is in shading.spec.ts.
import { countDifferent, DEMO_URL, expect, expectShaded, pixelsOf, test } from './support';

test('the demo shows the teapot in three shaded viewports with a panel', async ({ page }) => {
  await page.goto(DEMO_URL);
  await expect(page.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const images = [];
  for (const model of ['flat', 'gouraud', 'phong']) {
    const canvas = page.locator(`[data-shading="${model}"] canvas`);
    const image = await pixelsOf(canvas);
    expectShaded(image, model);
    images.push(image);
    await expect(canvas).toHaveScreenshot(`demo-${model}.png`, { maxDiffPixels: 0 });
  }
  expect(countDifferent(images[0]!, images[1]!, 2)).toBeGreaterThan(500);
  expect(countDifferent(images[1]!, images[2]!, 2)).toBeGreaterThan(200);
  await expect(page.getByLabel('light x', { exact: true })).toBeVisible();
});

test('the demo switches meshes', async ({ page }) => {
  await page.goto(DEMO_URL);
  await expect(page.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const before = await pixelsOf(page.locator('[data-shading="phong"] canvas'));
  await page.getByLabel('Mesh', { exact: true }).selectOption('torus-knot');
  await expect(page.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const after = await pixelsOf(page.locator('[data-shading="phong"] canvas'));
  expectShaded(after, 'torus knot');
  expect(countDifferent(before, after, 2)).toBeGreaterThan(1000);
});
