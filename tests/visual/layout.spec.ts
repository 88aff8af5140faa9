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
  expect(await cells.evaluateAll((els) => els.map((e) => e.getAttribute('data-shading')))).toEqual([
    'flat',
    'gouraud',
    'phong',
  ]);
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
    const topmost = await page.evaluate(({ x, y }) => document.elementFromPoint(x, y)?.tagName, {
      x: box.x + box.width / 2,
      y: box.y + box.height / 2,
    });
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
  for (const [model, name] of [
    ['flat', 'Flat'],
    ['gouraud', 'Gouraud'],
    ['phong', 'Phong'],
  ]) {
    const canvas = page.locator(`#a [data-shading="${model}"] canvas`);
    await expect(canvas).toHaveAttribute('tabindex', '0');
    await expect(canvas).toHaveAttribute('aria-label', new RegExp(`^${name} shading`));
  }
  await page.keyboard.press('Tab');
  await expect(page.locator('#a [data-shading="flat"] canvas')).toBeFocused();
});

/** The boxes of instance `id`: root, canvases in model order, panel (if any), and the rightmost edge of anything in it. */
async function layoutOf(page: import('@playwright/test').Page, id: string) {
  return page.evaluate((instance) => {
    const root = document.querySelector(`#${instance} [data-shading-viewports]`) as HTMLElement;
    const box = (element: Element) => {
      const r = element.getBoundingClientRect();
      return { x: r.x, y: r.y, width: r.width, height: r.height, right: r.right, bottom: r.bottom };
    };
    // Whether the centre of each canvas is the canvas itself (nothing over it), looked at on screen.
    const uncovered = [...root.querySelectorAll('[data-shading]')].map((cell) => {
      cell.scrollIntoView({ block: 'center' });
      const canvas = cell.querySelector('canvas');
      const b = box(canvas ?? cell);
      return document.elementFromPoint(b.x + b.width / 2, b.y + b.height / 2) === canvas;
    });
    root.scrollIntoView({ block: 'start' });
    const canvases = [...root.querySelectorAll('[data-shading]')].map((cell, i) => {
      const canvas = cell.querySelectorAll('canvas');
      return {
        ...box(canvas[0] ?? cell),
        model: cell.getAttribute('data-shading') ?? '',
        canvasCount: canvas.length,
        uncovered: uncovered[i],
      };
    });
    const panel = root.querySelector('[data-shading-panel]');
    // Sideways overflow would make the root (or the panel) wider inside than out; what a folded panel clips is not overflow.
    const overflow = Math.max(root.scrollWidth - root.clientWidth, panel ? panel.scrollWidth - panel.clientWidth : 0);
    return {
      root: box(root),
      arrangement: root.getAttribute('data-arrangement'),
      canvases,
      panel: panel && box(panel),
      overflow,
      pageWidth: document.documentElement.scrollWidth,
      windowWidth: innerWidth,
    };
  }, id);
}

// Widths around each threshold: three squares of 160 beside the 280 px panel need 764 px; two squares in a row 322.
const NARROW_CASES = [
  { width: 764, controls: true, arrangement: 'beside', perRow: 3 },
  { width: 763, controls: true, arrangement: 'rows', perRow: 3 },
  { width: 390, controls: true, arrangement: 'rows', perRow: 2 },
  { width: 322, controls: true, arrangement: 'rows', perRow: 2 },
  { width: 321, controls: true, arrangement: 'rows', perRow: 1 },
  { width: 150, controls: true, arrangement: 'rows', perRow: 1 },
  { width: 484, controls: false, arrangement: 'beside', perRow: 3 },
  { width: 483, controls: false, arrangement: 'rows', perRow: 2 },
] as const;

test('narrow containers: every viewport at least 160 px wide (rows of squares), the panel below them, nothing sideways', async ({
  page,
}) => {
  await openHarness(page);
  for (const { width, controls, arrangement, perRow } of NARROW_CASES) {
    const what = `${width} px, controls ${controls}`;
    // A fresh instance for each case, as a page would mount it.
    const id = `w${width}${controls ? 'c' : ''}`;
    await renderInstances(page, [{ id, geometry: 'sphere', width, props: { controls } }]);
    await waitReady(page, id);
    await expect(page.locator(`#${id} [data-shading-viewports]`), what).toHaveAttribute(
      'data-arrangement',
      arrangement,
    );
    const layout = await layoutOf(page, id);
    expect(
      layout.canvases.map((c) => c.model),
      what,
    ).toEqual(['flat', 'gouraud', 'phong']);
    for (const c of layout.canvases) {
      expect(c.canvasCount, `${what}: ${c.model} holds one canvas`).toBe(1);
      expect(
        c.width,
        `${what}: ${c.model} is at least 160 px wide, or as wide as the container`,
      ).toBeGreaterThanOrEqual(Math.min(160, width) - 0.5);
      expect(c.x, `${what}: ${c.model} inside the root`).toBeGreaterThanOrEqual(layout.root.x - 0.5);
      expect(c.right, `${what}: ${c.model} inside the root`).toBeLessThanOrEqual(layout.root.right + 0.5);
      expect(c.uncovered, `${what}: nothing covers ${c.model}`).toBe(true);
      if (arrangement === 'rows')
        expect(Math.abs(c.width - c.height), `${what}: ${c.model} is square`).toBeLessThanOrEqual(1);
    }
    // perRow viewports share the first row; the rest sit below, none overlapping another.
    const rows = [...new Set(layout.canvases.map((c) => Math.round(c.y)))];
    expect(layout.canvases.filter((c) => Math.round(c.y) === rows[0]).length, what).toBe(perRow);
    for (const [i, a] of layout.canvases.entries()) {
      for (const b of layout.canvases.slice(i + 1)) {
        const apart = a.right <= b.x + 0.5 || b.right <= a.x + 0.5 || a.bottom <= b.y + 0.5 || b.bottom <= a.y + 0.5;
        expect(apart, `${what}: ${a.model} and ${b.model} do not overlap`).toBe(true);
      }
    }
    if (controls && arrangement === 'rows') {
      const lowest = Math.max(...layout.canvases.map((c) => c.bottom));
      expect(layout.panel!.y, `${what}: the panel is below the pictures`).toBeGreaterThanOrEqual(lowest - 0.5);
      expect(layout.panel!.width, `${what}: the panel takes the root's width`).toBeCloseTo(layout.root.width, 0);
    }
    if (controls && arrangement === 'beside')
      expect(layout.panel!.x, `${what}: the panel is beside the pictures`).toBeGreaterThanOrEqual(
        Math.max(...layout.canvases.map((c) => c.right)) - 0.5,
      );
    expect(layout.overflow, `${what}: nothing in the figure reaches past its right edge`).toBeLessThanOrEqual(0);
    expect(layout.pageWidth, `${what}: the page does not scroll sideways`).toBeLessThanOrEqual(layout.windowWidth);
  }
});

test('narrow: the panel starts folded below the pictures and opens there, not over them and fitting 320 px', async ({
  page,
}) => {
  await openHarness(page);
  // 320 px: the narrowest phones in use (iPhone SE, first generation).
  await renderInstances(page, [{ id: 'a', geometry: 'sphere', width: 320, props: {} }]);
  await waitReady(page, 'a');
  const lightX = page.locator('#a').getByLabel('light x', { exact: true });
  const panel = page.locator('#a [data-shading-panel]');
  await expect(page.locator('#a').getByText('Shading', { exact: true })).toBeVisible();
  // Folded: only leva's title bar.
  expect((await panel.boundingBox())!.height).toBeLessThan(60);
  await page.locator('#a [data-shading-panel] svg').first().click();
  await expect.poll(async () => (await panel.boundingBox())!.height).toBeGreaterThan(200);
  await expect(lightX).toBeVisible();
  const layout = await layoutOf(page, 'a');
  // Both measured at one scroll position (leva scrolls the page to the panel when it has opened).
  const [inputTop, lowest] = await lightX.evaluate((input) => [
    input.getBoundingClientRect().top,
    Math.max(
      ...[...document.querySelectorAll('#a [data-shading] canvas')].map((c) => c.getBoundingClientRect().bottom),
    ),
  ]);
  expect(inputTop).toBeGreaterThan(lowest!);
  for (const c of layout.canvases) expect(c.uncovered, c.model).toBe(true);
  expect(layout.overflow).toBeLessThanOrEqual(0);
});

test('a container resized narrow rearranges its viewports live, and back', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [{ id: 'a', geometry: 'sphere', width: 1100, props: {} }]);
  await waitReady(page, 'a');
  const root = page.locator('#a [data-shading-viewports]');
  await expect(root).toHaveAttribute('data-arrangement', 'beside');
  await page.locator('#a').evaluate((container) => (container.style.width = '390px'));
  await expect(root).toHaveAttribute('data-arrangement', 'rows');
  await expect
    .poll(async () => (await layoutOf(page, 'a')).canvases.map((c) => Math.round(c.width)))
    .toEqual([194, 194, 194]);
  await page.locator('#a').evaluate((container) => (container.style.width = '1100px'));
  await expect(root).toHaveAttribute('data-arrangement', 'beside');
  await expect
    .poll(async () => (await layoutOf(page, 'a')).canvases.map((c) => Math.round(c.width)))
    .toEqual([272, 272, 272]);
});

test('narrow with a fixed height: the figure keeps its squares and scrolls inside the container', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [{ id: 'a', geometry: 'sphere', width: 390, height: 300, props: {} }]);
  await waitReady(page, 'a');
  const layout = await layoutOf(page, 'a');
  expect(layout.root.height).toBeCloseTo(300, 0);
  for (const c of layout.canvases) expect(c.width, c.model).toBeGreaterThanOrEqual(160);
  // What does not fit is reached by scrolling the figure, not drawn over the page below the container.
  const scrolled = await page.locator('#a [data-shading-viewports]').evaluate((root) => {
    const bottom = root.getBoundingClientRect().bottom;
    const below = document.elementFromPoint(20, bottom + 5);
    root.scrollTop = root.scrollHeight;
    const panel = root.querySelector('[data-shading-panel]')!.getBoundingClientRect();
    return { scrollTop: root.scrollTop, belowIsFigure: root.contains(below), panelBottom: panel.bottom, bottom };
  });
  expect(scrolled.belowIsFigure).toBe(false);
  expect(scrolled.scrollTop).toBeGreaterThan(0);
  expect(scrolled.panelBottom).toBeLessThanOrEqual(scrolled.bottom + 0.5);
});
