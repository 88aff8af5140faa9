// Proves a keyboard-only journey through the figure in the demo, each step seen in the canvas pixels or the state: Tab
// reaches a viewport and the arrow keys turn it, Home puts it back pixel for pixel, the folded panel of the narrow
// "rows" layout opens from the keyboard and a light typed there changes the picture. The lab's journey is in
// a11yLab.spec.ts. It does not measure focus rings (figureAccess.spec.ts, panelA11y.spec.ts) or run axe (a11y.spec.ts).
import type { Locator } from '@playwright/test';
import { tabTo } from './a11yAudit';
import { DEMO_URL, expect, shownPictures, test } from './support';

/** How many pixels of two pictures of one canvas differ by more than 2 levels in some channel. */
async function differing(canvas: Locator, before: number[]): Promise<number> {
  const [now] = await shownPictures(canvas);
  let count = 0;
  for (let i = 0; i < before.length; i += 4)
    if ([0, 1, 2].some((c) => Math.abs((now!.data[i + c] as number) - (before[i + c] as number)) > 2)) count++;
  return count;
}

test('keyboard only: Tab to a viewport and turn it, Home resets it, the folded panel opens and the light changes', async ({
  page,
}) => {
  // 700 px: the rows layout, whose panel starts folded below the pictures.
  await page.setViewportSize({ width: 700, height: 900 });
  await page.goto(DEMO_URL);
  const root = page.locator('[data-shading-viewports]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  await expect(root).toHaveAttribute('data-arrangement', 'rows');
  const canvas = page.locator('[data-shading="phong"] canvas');
  const [start] = await shownPictures(canvas);

  await tabTo(page, '[data-shading="phong"] canvas');
  for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowRight');
  await expect.poll(() => differing(canvas, start!.data), { message: 'the arrow keys turned it' }).toBeGreaterThan(500);
  await page.keyboard.press('Home');
  await expect.poll(() => differing(canvas, start!.data), { message: 'Home put it back' }).toBe(0);

  const toggle = root.locator('[data-shading-panel] button[aria-expanded]').first();
  await tabTo(page, '[data-shading-panel] button[aria-expanded="false"]');
  await page.keyboard.press('Enter');
  await expect(toggle).toHaveAttribute('aria-expanded', 'true');
  await tabTo(page, 'input[id^="lightX"]');
  await page.keyboard.press('ControlOrMeta+A');
  await page.keyboard.type('-4');
  await page.keyboard.press('Enter');
  await expect(root.getByLabel('light x', { exact: true })).toHaveValue('-4.0');
  await expect.poll(() => differing(canvas, start!.data), { message: 'the light moved' }).toBeGreaterThan(500);
});
