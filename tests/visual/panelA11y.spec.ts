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
  instanceRoot,
  openHarness,
  pixelsOf,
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

async function figure(page: Page, width: number, geometry: 'sphere' | 'teapot' = 'sphere') {
  await openHarness(page);
  await renderInstances(page, [{ id: 'a', geometry, width, props: { antialias: false } }]);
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

/** The pictures of instance a, by model. */
async function pictures(page: Page): Promise<Record<string, Pixels>> {
  await waitReady(page, 'a');
  return Object.fromEntries(await Promise.all(MODELS.map(async (m) => [m, await pixelsOf(canvasOf(page, 'a', m))])));
}

for (const width of [640, 320])
  test(`rows layout at ${width} px: the folded panel opens from the keyboard, and its light input changes the pictures`, async ({
    page,
  }) => {
    await page.setViewportSize({ width, height: 900 });
    await figure(page, width);
    await expect(instanceRoot(page, 'a')).toHaveAttribute('data-arrangement', 'rows');
    const title = panel(page).getByRole('button', { name: 'Shading' });
    await expect(title).toHaveAttribute('aria-expanded', 'false');
    const before = await pictures(page);
    await canvasOf(page, 'a', 'phong').focus();
    await page.keyboard.press('Tab');
    await expect(title).toBeFocused();
    await page.keyboard.press('Enter');
    await expect(title).toHaveAttribute('aria-expanded', 'true');
    await page.keyboard.press('Tab');
    const lightX = panel(page).getByLabel('light x', { exact: true });
    await expect(lightX).toBeFocused();
    await expect(lightX).toBeInViewport();
    await page.keyboard.press('ControlOrMeta+A');
    await page.keyboard.type('-8');
    await page.keyboard.press('Enter');
    await expect(lightX).toHaveValue('-8.0');
    const after = await pictures(page);
    for (const m of MODELS)
      expect(countDifferent(before[m]!, after[m]!, 8), `${m} is lit from the left now`).toBeGreaterThan(500);
  });

test('debug checkboxes are named with their model, shown only in their open folder, and Space on one changes its own picture', async ({
  page,
}) => {
  await figure(page, 1100);
  await expect(page.getByRole('checkbox', { name: /wireframe/ })).toHaveCount(0);
  await panel(page).getByRole('button', { name: 'debug phong' }).press('Enter');
  await expect(page.getByRole('checkbox', { name: /wireframe/ })).toHaveCount(1);
  const wireframe = page.getByRole('checkbox', { name: 'Phong: wireframe', exact: true });
  // leva draws the box beside the real checkbox (0 px, transparent): the real one is there, named.
  for (const view of ['normals', 'wireframe', 'light'])
    await expect(page.getByRole('checkbox', { name: `Phong: ${view}`, exact: true })).toHaveCount(1);
  const before = await pictures(page);
  await wireframe.focus();
  await page.keyboard.press('Space');
  await expect(wireframe).toBeChecked();
  const after = await pictures(page);
  expect(MODELS.filter((m) => countDifferent(before[m]!, after[m]!, 8) > 0)).toEqual(['phong']);
});

test('each panel is a group named after its figure', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [
    { id: 'a', geometry: 'sphere', width: 1100, props: { antialias: false } },
    { id: 'b', geometry: 'sphere', width: 1100, props: { antialias: false, models: ['phong'] } },
  ]);
  await waitReady(page, 'a');
  await waitReady(page, 'b');
  await expect(page.locator('#a').getByRole('group', { name: 'Shading controls: Flat, Gouraud, Phong' })).toHaveCount(
    1,
  );
  await expect(page.locator('#b').getByRole('group', { name: 'Shading controls: Phong' })).toHaveCount(1);
});

test('"reset view" puts turned views back, as a double-click does', async ({ page }) => {
  await figure(page, 1100, 'teapot');
  const start = await pictures(page);
  await canvasOf(page, 'a', 'phong').focus();
  for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowRight');
  await panel(page).getByRole('button', { name: 'reset view' }).focus();
  const turned = await pictures(page);
  expect(countDifferent(start.phong!, turned.phong!, 8), 'the view turned').toBeGreaterThan(500);
  await page.keyboard.press('Enter');
  const reset = await pictures(page);
  for (const m of MODELS) expect(countDifferent(start[m]!, reset[m]!, 1), m).toBeLessThanOrEqual(4);
});

test('the embed-code box opens after its button with focus in it; Escape closes it and focus goes back', async ({
  page,
  context,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await figure(page, 1100);
  const button = panel(page).getByRole('button', { name: 'embed code', exact: true });
  await button.focus();
  await page.keyboard.press('Enter');
  const box = panel(page).locator('[data-shading-embed-code]');
  await expect(box).toBeFocused();
  await expect(box).toBeInViewport();
  // Next in the Tab order after the button: Tab goes into the box, Shift+Tab from there back to the button.
  await page.keyboard.press('Tab');
  const close = box.getByRole('button', { name: 'Close the embed code' });
  await expect(close).toBeFocused();
  await page.keyboard.press('Shift+Tab');
  await expect(button).toBeFocused();
  await box.locator('[data-embed-form="iframe"]').focus();
  await page.keyboard.press('Escape');
  await expect(box).toHaveCount(0);
  await expect(button).toBeFocused();
  // The close button gives focus back too.
  await page.keyboard.press('Enter');
  await expect(box).toBeFocused();
  await close.press('Enter');
  await expect(box).toHaveCount(0);
  await expect(button).toBeFocused();
});

/** The folded panel of a figure in the rows layout (so it is not scrolled inside), opened with its phong folder. */
async function openPanel(page: Page) {
  await page.setViewportSize({ width: 640, height: 800 });
  await figure(page, 640);
  await panel(page).getByRole('button', { name: 'Shading' }).click();
  await panel(page).getByRole('button', { name: 'debug phong' }).click();
  await page.mouse.move(0, 0);
}

/**
 * The contrast of each control's edge against the row around it, from a screenshot of the whole page: the drawn box of
 * an unchecked checkbox, of a select and of a number input (its left edge against 3 px left of it), and a slider's
 * track (its unfilled end against 4 px above it). The most contrasting of the edge's two outer pixel columns (rows).
 */
async function edgeContrasts(page: Page): Promise<Record<string, number>> {
  const boxes = await panel(page).evaluate((root) => {
    const rect = (e: Element) => {
      const r = e.getBoundingClientRect();
      return { x: r.left + scrollX, y: r.top + scrollY, width: r.width, height: r.height };
    };
    const wireframe = root.querySelector('input[id^="phongWireframe"]')!;
    const zoom = root.querySelector('input[id^="zoom"]')!;
    return {
      checkbox: rect(wireframe.nextElementSibling!),
      select: rect(root.querySelector('select[id^="material"]')!.nextElementSibling!),
      input: rect(zoom.parentElement!),
      track: rect(zoom.parentElement!.previousElementSibling!.firstElementChild!),
    };
  });
  const png = PNG.sync.read(await page.screenshot({ fullPage: true, animations: 'disabled', caret: 'hide' }));
  const image = { width: png.width, height: png.height, data: png.data };
  const result: Record<string, number> = {};
  for (const [name, box] of Object.entries(boxes)) {
    if (name === 'track') {
      const x = Math.floor(box.x + box.width - 4);
      const top = Math.floor(box.y);
      const outside = at(image, x, top - 4);
      result[name] = Math.max(contrast(at(image, x, top), outside), contrast(at(image, x, top + 1), outside));
    } else {
      const y = Math.floor(box.y + box.height / 2);
      const left = Math.round(box.x);
      const outside = at(image, left - 3, y);
      result[name] = Math.max(contrast(at(image, left, y), outside), contrast(at(image, left + 1, y), outside));
    }
  }
  return result;
}

test('control edges and slider tracks are at least 3:1, in forced-colours mode too', async ({ page }) => {
  await openPanel(page);
  const normal = await edgeContrasts(page);
  for (const [name, ratio] of Object.entries(normal))
    expect(ratio, `${name} edge ${ratio.toFixed(2)}:1`).toBeGreaterThanOrEqual(3);
  await page.emulateMedia({ forcedColors: 'active' });
  const forced = await edgeContrasts(page);
  for (const [name, ratio] of Object.entries(forced))
    expect(ratio, `forced colours: ${name} edge ${ratio.toFixed(2)}:1`).toBeGreaterThanOrEqual(3);
});

// WCAG 1.4.12's overrides, as the bookmarklets that test it apply them.
const TEXT_SPACING = `* { line-height: 1.5 !important; letter-spacing: 0.12em !important; word-spacing: 0.16em !important; }
p { margin-bottom: 2em !important; }`;

test('with the text-spacing overrides no value is clipped: number inputs and selects show their whole text', async ({
  page,
}) => {
  await openPanel(page);
  await page.addStyleTag({ content: TEXT_SPACING });
  // "inverse-transpose", the longest option, in the normals select.
  await panel(page).locator('select[id^="normalMatrix"]').selectOption('inverse-transpose');
  await panel(page).getByLabel('light x', { exact: true }).fill('-15.5');
  await panel(page).getByLabel('light x', { exact: true }).press('Enter');
  const clipped = await panel(page).evaluate((root) => {
    const out: string[] = [];
    for (const input of root.querySelectorAll<HTMLInputElement>('input[type="text"]'))
      if (input.scrollWidth > input.clientWidth) out.push(`${input.id} "${input.value}"`);
    for (const select of root.querySelectorAll('select')) {
      const shown = select.nextElementSibling!;
      const chevron = shown.nextElementSibling!.getBoundingClientRect();
      const range = document.createRange();
      range.selectNodeContents(shown);
      const text = range.getBoundingClientRect();
      if (text.right > chevron.left || text.right > shown.getBoundingClientRect().right)
        out.push(`${select.id} "${shown.textContent}"`);
    }
    return out;
  });
  expect(clipped).toEqual([]);
});
