// Proves a figure on a phone respects the page (390 × 844 CSS px, 3 device pixels per px, touch, in headless
// Chromium through CDP touch events, which scroll the page as a finger does): the figure fits with each viewport at
// least 160 px wide and nothing sideways; a vertical swipe over it scrolls the page and turns nothing; a sideways drag
// turns the model and leaves the page where it was; a double tap resets it; a pinch zooms the figure and not the page; the canvases draw at
// devicePixelRatio capped at 2 unless pixel-ratio says otherwise; the wheel over a figure scrolls the page. It does not
// test a real phone's browser, nor iOS Safari.
import { devices, type CDPSession, type Page } from '@playwright/test';
import { EMBED_URL, countDifferent, expect, expectShaded, pixelsOf, test, type Pixels } from './support';

const { defaultBrowserType: _browser, ...iPhone } = devices['iPhone 13'];

/** One finger (or several) down, moved in `steps` straight steps to their ends, and lifted. */
async function touchGesture(cdp: CDPSession, from: Array<[number, number]>, to: Array<[number, number]>, steps = 10) {
  const at = (t: number) =>
    from.map(([x, y], i) => ({ x: x + (to[i]![0] - x) * t, y: y + (to[i]![1] - y) * t, id: i }));
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
  for (let step = 1; step <= steps; step++)
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(step / steps) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

/** Pixels that are not the background (#262626): how much of the canvas the model covers. */
function coverage(image: Pixels): number {
  let count = 0;
  for (let i = 0; i < image.data.length; i += 4)
    if (Math.abs((image.data[i] as number) - 38) + Math.abs((image.data[i + 2] as number) - 38) > 12) count++;
  return count;
}

async function openPhonePage(page: Page) {
  await page.goto(`${EMBED_URL}/phone.html`);
  const root = page.locator('#figure [data-shading-viewports]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  return root;
}

/** The figure's attributes as its embed code writes them now: `rotation` and `zoom` appear once a gesture changed them. */
const stateOf = (page: Page) =>
  page
    .locator('#figure')
    .evaluate((figure) =>
      Object.fromEntries(
        (figure as unknown as { embedCode(): { attributes: [string, string][] } }).embedCode().attributes,
      ),
    );

const centreOf = async (page: Page, model: string): Promise<[number, number]> => {
  const box = (await page.locator(`#figure [data-shading="${model}"] canvas`).boundingBox())!;
  return [box.x + box.width / 2, box.y + box.height / 2];
};

test.describe('on a 390 px touch phone', () => {
  test.use({ ...iPhone, viewport: { width: 390, height: 844 } });

  test('the figure fits: each viewport at least 160 px wide, nothing sideways, canvases at 2 device pixels per px', async ({
    page,
  }) => {
    await openPhonePage(page);
    expect(await page.evaluate(() => devicePixelRatio)).toBe(3);
    const sizes = await page.locator('#figure canvas').evaluateAll((canvases) =>
      canvases.map((c) => ({
        css: c.getBoundingClientRect().width,
        width: (c as HTMLCanvasElement).width,
        right: c.getBoundingClientRect().right,
      })),
    );
    expect(sizes).toHaveLength(3);
    for (const size of sizes) {
      expect(size.css).toBeGreaterThanOrEqual(160);
      expect(size.right).toBeLessThanOrEqual(390);
      expect(size.width).toBe(Math.round(size.css * 2));
    }
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
    for (const model of ['flat', 'gouraud', 'phong'])
      expectShaded(await pixelsOf(page.locator(`#figure [data-shading="${model}"] canvas`)), model);
  });

  test('pixel-ratio sets the cap: 3 draws at the phone’s 3, 1 at one pixel per px', async ({ page }) => {
    await openPhonePage(page);
    const ratio = () =>
      page
        .locator('#figure [data-shading="phong"] canvas')
        .evaluate((c) => (c as HTMLCanvasElement).width / c.getBoundingClientRect().width);
    await page.locator('#figure').evaluate((figure) => figure.setAttribute('pixel-ratio', '3'));
    await expect.poll(ratio).toBeCloseTo(3, 2);
    await page.locator('#figure').evaluate((figure) => figure.setAttribute('pixel-ratio', '1'));
    await expect.poll(ratio).toBeCloseTo(1, 2);
    expectShaded(await pixelsOf(page.locator('#figure [data-shading="phong"] canvas')), 'phong at pixel-ratio 1');
  });

  test('a vertical swipe over the figure scrolls the page and turns nothing', async ({ page }) => {
    await openPhonePage(page);
    const cdp = await page.context().newCDPSession(page);
    const [x, y] = await centreOf(page, 'flat');
    await touchGesture(cdp, [[x, y]], [[x, y - 220]]);
    await expect.poll(() => page.evaluate(() => scrollY)).toBeGreaterThan(100);
    expect((await stateOf(page)).rotation).toBeUndefined();
  });

  test('a sideways drag turns the model and leaves the page where it was', async ({ page }) => {
    await openPhonePage(page);
    const cdp = await page.context().newCDPSession(page);
    const flat = page.locator('#figure [data-shading="flat"] canvas');
    const before = await pixelsOf(flat);
    const scroll = await page.evaluate(() => [scrollX, scrollY]);
    const [x, y] = await centreOf(page, 'flat');
    await touchGesture(cdp, [[x - 60, y]], [[x + 60, y + 4]]);
    await expect.poll(async () => countDifferent(before, await pixelsOf(flat), 2)).toBeGreaterThan(500);
    expect(await page.evaluate(() => [scrollX, scrollY])).toEqual(scroll);
    // Only the dragged viewport turned, about the vertical axis (a yaw: y and w of the quaternion).
    const [flatTurn, ...others] = ((await stateOf(page)).rotation ?? '').split(' ');
    expect(others).toEqual(['gouraud:0,0,0,1', 'phong:0,0,0,1']);
    const [qx, qy] = flatTurn!.replace('flat:', '').split(',').map(Number);
    expect(Math.abs(qy!)).toBeGreaterThan(0.3);
    expect(Math.abs(qx!)).toBeLessThan(0.1);
  });

  test('a double tap puts the turned model back', async ({ page }) => {
    await openPhonePage(page);
    const cdp = await page.context().newCDPSession(page);
    const [x, y] = await centreOf(page, 'flat');
    await touchGesture(cdp, [[x - 60, y]], [[x + 60, y]]);
    await expect.poll(async () => (await stateOf(page)).rotation).toBeDefined();
    for (let tap = 0; tap < 2; tap++) await touchGesture(cdp, [[x, y]], [[x, y]], 1);
    await expect.poll(async () => (await stateOf(page)).rotation).toBeUndefined();
  });

  test('a pinch zooms the figure, not the page', async ({ page }) => {
    await openPhonePage(page);
    const cdp = await page.context().newCDPSession(page);
    const phong = page.locator('#figure [data-shading="phong"] canvas');
    const before = coverage(await pixelsOf(phong));
    const scroll = await page.evaluate(() => scrollY);
    const [x, y] = await centreOf(page, 'phong');
    await touchGesture(
      cdp,
      [
        [x - 20, y - 20],
        [x + 20, y + 20],
      ],
      [
        [x - 70, y - 70],
        [x + 70, y + 70],
      ],
    );
    await expect.poll(async () => coverage(await pixelsOf(phong))).toBeGreaterThan(before * 1.5);
    expect(await page.evaluate(() => visualViewport?.scale)).toBe(1);
    expect(await page.evaluate(() => scrollY)).toBe(scroll);
    // The zoom is the figure's, so it is in its embed code.
    expect(Number((await stateOf(page)).zoom)).toBeGreaterThan(1.5);
  });
});

test('with a mouse, the wheel over a figure scrolls the page and leaves the picture alone', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPhonePage(page);
  const phong = page.locator('#figure [data-shading="phong"] canvas');
  const before = await pixelsOf(phong);
  const [x, y] = await centreOf(page, 'phong');
  await page.mouse.move(x, y);
  await page.mouse.wheel(0, 300);
  await expect.poll(() => page.evaluate(() => scrollY)).toBeGreaterThan(100);
  expect(countDifferent(before, await pixelsOf(phong), 2)).toBe(0);
});
