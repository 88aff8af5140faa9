// Proves the DOM and layout contract: one root, one canvas per [data-shading] element in model order, equal squares by
// default, a fixed-height container shared by the viewports with the panel beside them (never over them), a
// collapsible panel, no inputs at all with controls={false}, and focusable, labelled canvases.
import { expect, openHarness, renderInstances, test, waitReady } from './support';

test('default: equal squares side by side, left to right flat, Gouraud, Phong, one canvas each', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [{ id: 'a', geometry: 'sphere', width: 1100, props: {} }]);
  await waitReady(page, 'a');
  const cells = page.locator('#a [data-shading]');
  await expect(cells).toHaveCount(3);
  expect(await cells.evaluateAll((els) => els.map((e) => e.getAttribute('data-shading')))).toEqual(['flat', 'gouraud', 'phong']);
  const boxes = [];
  for (let i = 0; i < 3; i++) {
    await expect(cells.nth(i).locator('canvas')).toHaveCount(1);
    boxes.push((await cells.nth(i).locator('canvas').boundingBox())!);
  }
  for (const box of boxes) {
    expect(Math.abs(box.width - box.height)).toBeLessThanOrEqual(1);
    expect(Math.abs(box.width - boxes[0]!.width)).toBeLessThanOrEqual(1);
    expect(Math.abs(box.y - boxes[0]!.y)).toBeLessThanOrEqual(1);
  }
  expect(boxes[0]!.x).toBeLessThan(boxes[1]!.x);
  expect(boxes[1]!.x).toBeLessThan(boxes[2]!.x);
  await expect(page.locator('#a > [data-shading-viewports]')).toHaveCount(1);
});

test('a 380 px high container: the viewports share its height and the panel sits beside them', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [{ id: 'a', geometry: 'sphere', width: 1100, height: 380, props: {} }]);
  await waitReady(page, 'a');
  const root = (await page.locator('#a [data-shading-viewports]').boundingBox())!;
  expect(root.height).toBeCloseTo(380, 0);
  const panel = (await page.locator('#a [data-shading-panel]').boundingBox())!;
  for (const model of ['flat', 'gouraud', 'phong']) {
    const box = (await page.locator(`#a [data-shading="${model}"] canvas`).boundingBox())!;
    expect(box.height, model).toBeCloseTo(380, 0);
    expect(box.width, model).toBeGreaterThan(200);
    expect(box.y + box.height).toBeLessThanOrEqual(root.y + root.height + 0.5);
    // Not covered: the canvas ends left of the panel.
    expect(box.x + box.width, `${model} is not under the panel`).toBeLessThanOrEqual(panel.x + 0.5);
    const topmost = await page.evaluate(({ x, y }) => document.elementFromPoint(x, y)?.tagName, { x: box.x + box.width / 2, y: box.y + box.height / 2 });
    expect(topmost).toBe('CANVAS');
  }
});

test('the panel collapses to its title bar; controls={false} renders no inputs', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [
    { id: 'a', geometry: 'sphere', width: 1100, props: {} },
    { id: 'b', geometry: 'sphere', width: 1100, props: { controls: false } },
  ]);
  await waitReady(page, 'a');
  await waitReady(page, 'b');
  const lightX = page.locator('#a').getByLabel('light x', { exact: true });
  await expect(lightX).toBeVisible();
  const panelContent = page.locator('#a [data-shading-panel] > div > div');
  expect((await panelContent.boundingBox())!.height).toBeGreaterThan(200);
  // leva's collapse chevron is the first icon of its title bar; the content folds away, the title stays.
  await page.locator('#a [data-shading-panel] svg').first().click();
  await expect.poll(async () => (await panelContent.boundingBox())!.height).toBeLessThan(60);
  await expect(page.locator('#a').getByText('Shading', { exact: true })).toBeVisible();
  // Collapsing the panel changes nothing in the pictures' layout.
  await expect(page.locator('#a [data-shading="phong"] canvas')).toBeVisible();
  await expect(page.locator('#b input, #b select, #b button')).toHaveCount(0);
});

test('each canvas is focusable and labelled with its shading model', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [{ id: 'a', geometry: 'sphere', width: 1100, props: { controls: false } }]);
  await waitReady(page, 'a');
  for (const [model, name] of [['flat', 'Flat'], ['gouraud', 'Gouraud'], ['phong', 'Phong']]) {
    const canvas = page.locator(`#a [data-shading="${model}"] canvas`);
    await expect(canvas).toHaveAttribute('tabindex', '0');
    await expect(canvas).toHaveAttribute('aria-label', new RegExp(`^${name} shading`));
  }
  await page.keyboard.press('Tab');
  await expect(page.locator('#a [data-shading="flat"] canvas')).toBeFocused();
});
