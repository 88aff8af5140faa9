// Proves exclusive interaction: a drag, an arrow key or a double-click changes only its own viewport, all three when
// linked; a leva control changes the picture and follows the props. It does not check rotation angles exactly.
import type { Page } from '@playwright/test';
import {
  canvasOf,
  countDifferent,
  expect,
  openHarness,
  pixelsOf,
  renderInstances,
  test,
  waitReady,
  type Pixels,
} from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;

async function snapshot(page: Page): Promise<Record<string, Pixels>> {
  await waitReady(page, 'a');
  const images = await Promise.all(MODELS.map((m) => pixelsOf(canvasOf(page, 'a', m))));
  return Object.fromEntries(MODELS.map((m, i) => [m, images[i]!]));
}

function changed(before: Record<string, Pixels>, after: Record<string, Pixels>) {
  return MODELS.filter((m) => countDifferent(before[m]!, after[m]!, 0) > 0);
}

async function drag(page: Page, model: string, dx: number, dy: number) {
  const box = (await canvasOf(page, 'a', model).boundingBox())!;
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx / 2, y + dy / 2, { steps: 3 });
  await page.mouse.move(x + dx, y + dy, { steps: 3 });
  await page.mouse.up();
}

const teapot = (props: Record<string, unknown> = {}) => [
  { id: 'a', geometry: 'teapot' as const, width: 1100, props: { antialias: false, ...props } },
];

test('a drag rotates only its own viewport; double-click resets it', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, teapot());
  const start = await snapshot(page);
  await drag(page, 'gouraud', 80, 30);
  const dragged = await snapshot(page);
  expect(changed(start, dragged)).toEqual(['gouraud']);

  await drag(page, 'flat', -50, 0);
  const both = await snapshot(page);
  expect(changed(dragged, both)).toEqual(['flat']);

  await canvasOf(page, 'a', 'gouraud').dblclick();
  const reset = await snapshot(page);
  expect(changed(start, reset)).toEqual(['flat']);
});

test('when linked, a drag in one viewport rotates all three alike', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, teapot({ linked: true }));
  const start = await snapshot(page);
  await drag(page, 'phong', 90, -20);
  const after = await snapshot(page);
  expect(changed(start, after)).toEqual(['flat', 'gouraud', 'phong']);

  // Same rotation everywhere: an unlinked instance dragged the same way in each viewport gives the same pictures.
  await renderInstances(page, []);
  await renderInstances(page, teapot({ linked: false }));
  await snapshot(page);
  for (const m of MODELS) await drag(page, m, 90, -20);
  const separately = await snapshot(page);
  for (const m of MODELS)
    expect(countDifferent(after[m]!, separately[m]!, 2), m).toBeLessThan(after[m]!.width * after[m]!.height * 0.002);
});

test('arrow keys rotate the focused viewport only', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, teapot());
  const start = await snapshot(page);
  await canvasOf(page, 'a', 'phong').focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowUp');
  const after = await snapshot(page);
  expect(changed(start, after)).toEqual(['phong']);
});

test('a leva control moves the light in all viewports, and the panel follows the props', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, teapot({ light: { position: [3, 4, 5] } }));
  const start = await snapshot(page);
  const lightX = page.locator('#a').getByLabel('light x', { exact: true });
  await expect(lightX).toHaveValue('3.0');
  await lightX.fill('-6');
  await lightX.press('Enter');
  await expect(lightX).toHaveValue('-6.0');
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  const after = await snapshot(page);
  expect(changed(start, after)).toEqual(['flat', 'gouraud', 'phong']);

  await renderInstances(page, teapot({ light: { position: [1, 2, 3] }, material: 'jade' }));
  await waitReady(page, 'a');
  await expect(lightX).toHaveValue('1.0');
  await expect(page.locator('#a').getByLabel('light z', { exact: true })).toHaveValue('3.0');
});

test('the rotation prop starts a viewport where the arrow keys would take it; drags turn from there, a double-click goes back', async ({
  page,
}) => {
  await openHarness(page);
  // One press of ArrowRight turns the view by KEY_ROTATION_RADIANS (10°) about the screen's vertical. Width 964:
  // whole-pixel 320 px viewports, so the second instance's screenshots are not resampled at a fractional offset.
  const half = Math.PI / 36;
  await renderInstances(page, [
    {
      id: 'a',
      geometry: 'teapot',
      width: 964,
      props: { antialias: false, rotation: { phong: [0, Math.sin(half), 0, Math.cos(half)] }, controls: false },
    },
    { id: 'b', geometry: 'teapot', width: 964, props: { antialias: false, controls: false } },
  ]);
  const shots = async (id: string) => {
    await waitReady(page, id);
    return Object.fromEntries(
      await Promise.all(MODELS.map(async (m) => [m, await pixelsOf(canvasOf(page, id, m))] as const)),
    );
  };
  const a = await shots('a');
  const unturned = await shots('b');
  expect(countDifferent(a.phong!, unturned.phong!, 1), 'the prop turns the phong viewport').toBeGreaterThan(1000);
  await canvasOf(page, 'b', 'phong').focus();
  await page.keyboard.press('ArrowRight');
  // The focus ring is drawn over the canvas: blur it before comparing pictures.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  const b = await shots('b');
  for (const m of MODELS) expect(countDifferent(a[m]!, b[m]!, 1), m).toBeLessThanOrEqual(4);

  await drag(page, 'phong', 60, 10);
  expect(countDifferent(a.phong!, (await shots('a')).phong!, 1)).toBeGreaterThan(1000);
  await canvasOf(page, 'a', 'phong').dblclick();
  expect(countDifferent(a.phong!, (await shots('a')).phong!, 1)).toBeLessThanOrEqual(4);
});
