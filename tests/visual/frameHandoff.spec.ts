// Proves how a frame of the page's shared renderer reaches the canvas a viewport shows, from outside: the page's one
// context (made without antialiasing) draws each view in its own canvas's pixels, copied into the viewport's 2D canvas
// (drawImage); an antialiased view is drawn through a multisampled render target first. In each, the canvas on the
// page holds exactly the picture the viewport draws (readViewportPixels draws it again, in a render target with the
// view's samples), at seeded fractional sizes, lights and turns; and the antialiased pictures differ from the others
// only near edges, with values between theirs. The pictures' rightness against the lighting equation is proved by
// reference*.spec.ts.
import type { Browser, Page } from '@playwright/test';
import { readViewportPixels } from '../../packages/shading-viewports/src/testing';
import { seededRandom } from '../oracles/seededRandom';
import { expect, openHarness, renderInstances, shownPictures, test, waitReady, type ShownPicture } from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;

/** The two ways a view is drawn: straight into the context's picture, or through a 4-sample render target. */
const WAYS = { 'no antialiasing': false, antialiased: true } as const;
type Way = keyof typeof WAYS;

async function openWay(browser: Browser): Promise<{ page: Page; problems: string[] }> {
  const page = await browser.newPage();
  const problems: string[] = [];
  page.on('console', (message) => message.type() === 'error' && problems.push(message.text()));
  page.on('pageerror', (error) => problems.push(error.message));
  await openHarness(page);
  return { page, problems };
}

test('antialiased or not, each viewport canvas shows exactly the picture it draws, and the ways agree off edges', async ({
  browser,
}) => {
  test.setTimeout(120_000);
  const random = seededRandom(2112);
  // A fractional width (canvases of floor(CSS × ratio) pixels), a seeded light and turn.
  const width = 700 + Math.round(random() * 300) + 0.5;
  const light = { position: [random() * 8 - 4, random() * 8 - 4, 2 + random() * 4] };
  const shown: Partial<Record<Way, ShownPicture[]>> = {};
  for (const way of Object.keys(WAYS) as Way[]) {
    const props = { controls: false, antialias: WAYS[way], light, mesh: 'teapot' };
    const { page, problems } = await openWay(browser);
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
    ).toEqual(MODELS.map(() => '2d'));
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
  // Antialiasing changes edge pixels only: some differ, nearly each between its neighbours' values without it.
  for (const [i, model] of MODELS.entries()) {
    const plain = shown['no antialiasing']![i]!;
    const smooth = shown.antialiased![i]!;
    const row = plain.width * 4;
    let differing = 0;
    let unexplained = 0;
    for (let k = 0; k < plain.data.length; k++) {
      if (k % 4 === 3 || plain.data[k] === smooth.data[k]) continue;
      differing++;
      // The 3 × 3 pixels around it (a varying sampled off the triangle at an edge is extrapolated a little).
      const around = [-row - 4, -row, -row + 4, -4, 0, 4, row - 4, row, row + 4]
        .map((d) => plain.data[k + d])
        .filter((v) => v !== undefined);
      if (smooth.data[k]! < Math.min(...around) - 2 || smooth.data[k]! > Math.max(...around) + 2) unexplained++;
    }
    expect(differing, `${model}: antialiasing changes some pixels`).toBeGreaterThan(50);
    expect(differing / (plain.data.length * 0.75), `${model}: antialiasing changes edges only`).toBeLessThan(0.1);
    expect(unexplained / differing, `${model}: antialiased values lie between their neighbours'`).toBeLessThan(0.1);
  }
});
