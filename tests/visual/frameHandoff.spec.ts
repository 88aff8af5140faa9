// Proves both ways a frame of the page's shared renderer reaches the canvas a viewport shows, from outside: transferred
// whole from an OffscreenCanvas (transferToImageBitmap into a `bitmaprenderer` canvas, where the browser can) and
// copied into a 2D canvas (drawImage, where it cannot: no OffscreenCanvas, or one that makes no WebGL context). In
// each, the canvas on the page holds exactly the picture the viewport draws (readViewportPixels draws it again, in a
// render target), at seeded fractional sizes, lights and turns; and the three ways show the same pixels. The
// pictures' rightness against the lighting equation is proved by reference*.spec.ts, on the transfer path.
import type { Browser, Page } from '@playwright/test';
import { readViewportPixels } from '../../packages/shading-viewports/src/testing';
import { seededRandom } from '../oracles/seededRandom';
import { expect, openHarness, renderInstances, shownPictures, test, waitReady, type ShownPicture } from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;

/** How a page's frames reach the canvases: what its browser offers, changed before the page's scripts run. */
const WAYS = {
  transfer: null,
  'no OffscreenCanvas': () => {
    delete (window as unknown as { OffscreenCanvas?: unknown }).OffscreenCanvas;
  },
  'an OffscreenCanvas without WebGL': () => {
    const original = OffscreenCanvas.prototype.getContext as (this: OffscreenCanvas, ...args: unknown[]) => unknown;
    (OffscreenCanvas.prototype as unknown as { getContext: unknown }).getContext = function (
      this: OffscreenCanvas,
      ...args: unknown[]
    ) {
      return args[0] === 'webgl2' || args[0] === 'webgl' ? null : original.apply(this, args);
    };
  },
} as const;
type Way = keyof typeof WAYS;

async function openWay(browser: Browser, way: Way): Promise<{ page: Page; problems: string[] }> {
  const page = await browser.newPage();
  const problems: string[] = [];
  page.on('console', (message) => message.type() === 'error' && problems.push(message.text()));
  page.on('pageerror', (error) => problems.push(error.message));
  const change = WAYS[way];
  if (change) await page.addInitScript(change);
  await openHarness(page);
  return { page, problems };
}

test('transferred or copied, each viewport canvas shows exactly the picture it draws, and the ways agree', async ({
  browser,
}) => {
  test.setTimeout(120_000);
  const random = seededRandom(2112);
  // A fractional width (canvases of floor(CSS × ratio) pixels), a seeded light and turn.
  const width = 700 + Math.round(random() * 300) + 0.5;
  const light = { position: [random() * 8 - 4, random() * 8 - 4, 2 + random() * 4] };
  const props = { controls: false, antialias: false, light, mesh: 'teapot' };
  const shown: Partial<Record<Way, ShownPicture[]>> = {};
  for (const way of Object.keys(WAYS) as Way[]) {
    const { page, problems } = await openWay(browser, way);
    await renderInstances(page, [{ id: 'a', width, props }]);
    await waitReady(page, 'a');
    // A turn of the middle viewport only, as a drag would: the views differ in rotation too.
    await page.locator('#a [data-shading="gouraud"] canvas').press('ArrowRight');
    await page.locator('#a [data-shading="gouraud"] canvas').press('ArrowUp');
    await waitReady(page, 'a');
    await expect(page.locator('#a [data-shading-viewports]')).toHaveAttribute('data-renderer', 'gpu');
    const pictures = await shownPictures(page.locator('#a [data-shading] canvas'));
    expect(
      pictures.map((p) => p.context),
      `${way}: the canvases' contexts`,
    ).toEqual(MODELS.map(() => (way === 'transfer' ? 'bitmaprenderer' : '2d')));
    for (const [i, model] of MODELS.entries()) {
      const drawn = await readViewportPixels(page, model, '#a');
      const picture = pictures[i]!;
      expect([picture.width, picture.height], `${way}, ${model}: size`).toEqual([drawn.width, drawn.height]);
      const differing = picture.data.filter((value, k) => value !== drawn.data[k]).length;
      expect(differing, `${way}, ${model}: canvas values unlike the drawn picture's`).toBe(0);
      expect(new Set(picture.data.filter((_, k) => k % 4 === 0)).size, `${way}, ${model}: shaded`).toBeGreaterThan(50);
    }
    expect(problems, `${way}: console errors`).toEqual([]);
    shown[way] = pictures;
    await page.close();
  }
  for (const way of ['no OffscreenCanvas', 'an OffscreenCanvas without WebGL'] as const) {
    for (const [i, model] of MODELS.entries()) {
      expect(
        Buffer.compare(Buffer.from(shown[way]![i]!.data), Buffer.from(shown.transfer![i]!.data)),
        `${model}: ${way} shows what a transfer shows`,
      ).toBe(0);
    }
  }
});
