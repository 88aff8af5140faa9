// Proves the demo's address follows its figure: after a change in the panel and a drag, the URL holds the figure's
// attributes, and opening that URL in a fresh page shows the same three pictures and the same panel values. It does
// not test a mesh file of the visitor's own (a link cannot carry one).
import type { Page } from '@playwright/test';
import { countDifferent, DEMO_URL, expect, expectShaded, pixelsOf, test, type Pixels } from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;

async function pictures(page: Page): Promise<Pixels[]> {
  const out: Pixels[] = [];
  for (const model of MODELS) out.push(await pixelsOf(page.locator(`[data-shading="${model}"] canvas`)));
  return out;
}

test('a link to the demo reopens the figure as it was: panel changes, mesh and each viewport’s rotation', async ({
  page,
  context,
}) => {
  await page.goto(DEMO_URL);
  const root = page.locator('[data-shading-viewports]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  await page.getByLabel('Mesh', { exact: true }).selectOption('torus');
  await expect(root).toHaveAttribute('data-ready', 'true');
  const lightX = page.getByLabel('light x', { exact: true });
  await lightX.fill('-6');
  await lightX.press('Enter');
  await expect(root).toHaveAttribute('data-ready', 'true');
  const box = (await page.locator('[data-shading="gouraud"] canvas').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 20, { steps: 4 });
  await page.mouse.up();
  await expect
    .poll(() => new URL(page.url()).searchParams.get('rotation'))
    .toMatch(/^flat:0,0,0,1 gouraud:\S+ phong:0,0,0,1$/);
  const url = new URL(page.url());
  expect(url.searchParams.get('mesh')).toBe('torus');
  expect(url.searchParams.get('light')).toBe('-6,4,5');
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  const before = await pictures(page);

  const reopened = await context.newPage();
  await reopened.goto(page.url());
  await expect(reopened.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  await expect(reopened.getByLabel('light x', { exact: true })).toHaveValue('-6.0');
  const after = await pictures(reopened);
  for (const [i, model] of MODELS.entries()) {
    expectShaded(after[i]!, model);
    expect(countDifferent(before[i]!, after[i]!, 1), `${model} as the link reopens it`).toBe(0);
  }
});
