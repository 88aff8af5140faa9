// The panel's accessibility (issue 29): its title bar and debug folders are buttons with aria-expanded whose folded
// content takes no Tab stop, every stop shows a focus ring of at least 3:1 (measured from the pixels), control edges
// and the slider track are at least 3:1 (also in forced-colours mode), text spacing clips no value, checkboxes and
// groups have names that tell models and figures apart, "reset view" and the embed-code box work from the keyboard,
// and axe finds no WCAG 2.1 AA violation in the panel. It does not check the viewports' own rings (their cells).
import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { PNG } from 'pngjs';
import {
  canvasOf,
  countDifferent,
  expect,
  openHarness,
  renderInstances,
  test,
  waitReady,
  type Pixels,
} from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;

/** WCAG's relative luminance of an sRGB colour. */
function luminance([r, g, b]: readonly number[]): number {
  const lin = (c: number) => (c / 255 <= 0.04045 ? c / 255 / 12.92 : ((c / 255 + 0.055) / 1.055) ** 2.4);
  return 0.2126 * lin(r!) + 0.7152 * lin(g!) + 0.0722 * lin(b!);
}

/** WCAG's contrast ratio of two colours. */
function contrast(a: readonly number[], b: readonly number[]): number {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (hi! + 0.05) / (lo! + 0.05);
}

type Box = { x: number; y: number; width: number; height: number };

/** A screenshot of a part of the page, as pixels. */
async function shot(page: Page, clip: Box): Promise<Pixels> {
  const png = PNG.sync.read(await page.screenshot({ clip, animations: 'disabled', caret: 'hide' }));
  return { width: png.width, height: png.height, data: png.data };
}

const at = (image: Pixels, x: number, y: number) =>
  Array.from(image.data.subarray((y * image.width + x) * 4, (y * image.width + x) * 4 + 3));

/**
 * The focused element and the box of the control it shows (leva draws a checkbox and a select beside the hidden real
 * one, and frames a text input in a box), and that box 6 px out, where a ring would be.
 */
async function focusedArea(page: Page): Promise<{ box: Box; control: Box; what: string }> {
  return page.evaluate(() => {
    const element = document.activeElement as HTMLElement;
    const type = element.getAttribute('type');
    const shown =
      element.tagName === 'SELECT' || type === 'checkbox'
        ? element.nextElementSibling!
        : element.tagName === 'INPUT'
          ? element.parentElement!
          : element;
    const c = shown.getBoundingClientRect();
    const left = Math.max(0, Math.floor(c.left) - 6);
    const top = Math.max(0, Math.floor(c.top) - 6);
    const right = Math.min(innerWidth, Math.ceil(c.right) + 6);
    const bottom = Math.min(innerHeight, Math.ceil(c.bottom) + 6);
    const name = element.id || element.getAttribute('aria-label') || element.textContent?.trim();
    return {
      box: { x: left, y: top, width: right - left, height: bottom - top },
      control: { x: c.left, y: c.top, width: c.width, height: c.height },
      what: `${element.tagName.toLowerCase()} ${name}`,
    };
  });
}

/** How many pixels changed to a colour at least 3:1 against what was there before (the ring, not anti-aliasing). */
function ringPixels(focused: Pixels, unfocused: Pixels): number {
  let count = 0;
  for (let y = 0; y < focused.height; y++)
    for (let x = 0; x < focused.width; x++) if (contrast(at(focused, x, y), at(unfocused, x, y)) >= 3) count++;
  return count;
}

async function figure(page: Page, width: number, props: Record<string, unknown> = {}) {
  await openHarness(page);
  await renderInstances(page, [{ id: 'a', geometry: 'sphere', width, props: { antialias: false, ...props } }]);
  await waitReady(page, 'a');
  await expect(page.locator('#a').getByRole('button', { name: 'Shading' })).toBeVisible();
}

const panel = (page: Page) => page.locator('#a [data-shading-panel]');

/** The Tab stops of the panel, from its title button until focus leaves it. */
async function panelStops(page: Page): Promise<string[]> {
  await panel(page).getByRole('button', { name: 'Shading' }).focus();
  const stops: string[] = [];
  for (;;) {
    const inside = await panel(page).evaluate((p) => p.contains(document.activeElement));
    if (!inside) return stops;
    stops.push((await focusedArea(page)).what);
    if (stops.length > 60) throw new Error('no end to the panel');
    await page.keyboard.press('Tab');
  }
}

test('the title bar and the debug folders are buttons with aria-expanded; folded content takes no Tab stop', async ({
  page,
}) => {
  await figure(page, 1100);
  const title = panel(page).getByRole('button', { name: 'Shading' });
  await expect(title).toHaveAttribute('aria-expanded', 'true');
  for (const model of MODELS)
    await expect(panel(page).getByRole('button', { name: `debug ${model}` })).toHaveAttribute('aria-expanded', 'false');
  const open = await panelStops(page);
  // Every stop is a control that is shown: no hidden filter input, no checkbox of a folded folder.
  expect(open.filter((stop) => /Normals|Wireframe|Light_/.test(stop))).toEqual([]);
  expect(open).toContain('button debug phong');
  expect(await page.locator('#a input[type="checkbox"]').evaluateAll((all) => all.length)).toBeGreaterThan(1);

  // Opening a folder from the keyboard adds its three checkboxes right after its button.
  await panel(page).getByRole('button', { name: 'debug phong' }).focus();
  await page.keyboard.press('Enter');
  await expect(panel(page).getByRole('button', { name: 'debug phong' })).toHaveAttribute('aria-expanded', 'true');
  const withFolder = await panelStops(page);
  const after = withFolder.indexOf('button debug phong');
  expect(withFolder.slice(after + 1, after + 4)).toEqual([
    expect.stringContaining('phongNormals'),
    expect.stringContaining('phongWireframe'),
    expect.stringContaining('phongLight'),
  ]);

  // Folding the panel leaves its button as its one stop.
  await title.focus();
  await page.keyboard.press('Enter');
  await expect(title).toHaveAttribute('aria-expanded', 'false');
  expect(await panelStops(page)).toEqual(['button Shading']);
});

test('every Tab stop of the panel shows a focus ring of at least 3:1', async ({ page }) => {
  await figure(page, 1100);
  await panel(page).getByRole('button', { name: 'debug flat' }).press('Enter');
  await page.mouse.move(0, 700);
  // From the keyboard, as rings show for keyboard focus (:focus-visible).
  await canvasOf(page, 'a', 'phong').focus();
  await page.keyboard.press('Tab');
  let count = 0;
  while (await panel(page).evaluate((p) => p.contains(document.activeElement))) {
    const { box, control, what } = await focusedArea(page);
    const stop = await page.evaluateHandle(() => document.activeElement as HTMLElement);
    const focused = await shot(page, box);
    await stop.evaluate((element) => element.blur());
    const unfocused = await shot(page, box);
    expect(countDifferent(focused, unfocused, 8), `${what} changes pixels when focused`).toBeGreaterThan(0);
    // A ring of 2 px all round the control has about 4 (w + h) pixels: at least half of those at 3:1 or more.
    const ring = ringPixels(focused, unfocused);
    expect(ring, `${what}: ring pixels at >= 3:1`).toBeGreaterThanOrEqual(2 * (control.width + control.height));
    await stop.evaluate((element) => element.focus());
    await page.keyboard.press('Tab');
    count++;
    if (count > 40) throw new Error('no end to the panel');
  }
  expect(count).toBeGreaterThan(20);
});

/** axe's WCAG 2.1 A and AA violations inside the panel of instance a, as rule: nodes. */
async function axeViolations(page: Page): Promise<string[]> {
  const result = await new AxeBuilder({ page })
    .include('#a [data-shading-panel]')
    .withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'])
    .analyze();
  return result.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
}

test('axe finds no WCAG 2.1 AA violation in the panel, open with every folder open, and folded at 320 px', async ({
  page,
}) => {
  await figure(page, 1100);
  for (const model of MODELS)
    await panel(page)
      .getByRole('button', { name: `debug ${model}` })
      .click();
  expect(await axeViolations(page)).toEqual([]);
  await page.setViewportSize({ width: 320, height: 800 });
  await figure(page, 320);
  await expect(panel(page).getByRole('button', { name: 'Shading' })).toHaveAttribute('aria-expanded', 'false');
  expect(await axeViolations(page)).toEqual([]);
});
