// Proves the lifecycle of views in the page's shared renderer, from outside: a change of devicePixelRatio alone redraws
// every canvas at the new ratio; the shared drawing buffer shrinks when the large figure leaves; and views moved to
// the other context (antialias toggled) keep drawing every change afterwards (the old scene does not silence the
// new). It does not check the pictures against the reference (reference*.spec.ts do).
import type { Page } from '@playwright/test';
import { readViewportPixels } from '../../packages/shading-viewports/src/testing';
import { expect, openHarness, renderInstances, shownPictures, test, waitReady } from './support';

/** Keeps every WebGL2 context the page makes, to read its canvas's size from outside. */
async function keepContexts(page: Page) {
  await page.addInitScript(() => {
    const contexts: WebGL2RenderingContext[] = [];
    // On HTMLCanvasElement and OffscreenCanvas alike: the shared renderer draws on an OffscreenCanvas where it can.
    for (const proto of [HTMLCanvasElement.prototype, OffscreenCanvas.prototype]) {
      const original = proto.getContext as (this: EventTarget, ...args: unknown[]) => RenderingContext | null;
      (proto as unknown as { getContext: unknown }).getContext = function (this: EventTarget, ...args: unknown[]) {
        const context = original.apply(this, args);
        if (args[0] === 'webgl2' && context && !contexts.includes(context as WebGL2RenderingContext))
          contexts.push(context as WebGL2RenderingContext);
        return context;
      };
    }
    (window as unknown as { kept: WebGL2RenderingContext[] }).kept = contexts;
  });
}

/** The drawing-buffer size of the live shared contexts (the probe's released one left out). */
const sharedSizes = (page: Page) =>
  page.evaluate(() =>
    (window as unknown as { kept: WebGL2RenderingContext[] }).kept
      .filter((gl) => !gl.isContextLost())
      .map((gl) => [gl.canvas.width, gl.canvas.height]),
  );

test('a devicePixelRatio change alone redraws every canvas at the new ratio', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [{ id: 'a', geometry: 'sphere', width: 964, props: { controls: false } }]);
  await waitReady(page, 'a');
  const before = await readViewportPixels(page, 'phong', '#a');
  // A window moved to a screen of twice the density (Chromium's emulation re-evaluates media queries when the window's
  // metrics change, so the height moves by one pixel too; the figure's own size does not change, so no element is
  // resized and only the ratio's media query can tell).
  const session = await page.context().newCDPSession(page);
  await session.send('Emulation.setDeviceMetricsOverride', {
    width: 1280,
    height: 801,
    deviceScaleFactor: 2,
    mobile: false,
  });
  await expect.poll(() => page.evaluate(() => window.devicePixelRatio)).toBe(2);
  await expect.poll(async () => (await readViewportPixels(page, 'phong', '#a')).width).toBe(2 * before.width);
  await waitReady(page, 'a');
  const widths = await page
    .locator('#a [data-shading] canvas')
    .evaluateAll((canvases) => canvases.map((c) => (c as HTMLCanvasElement).width));
  expect(widths).toEqual([2 * before.width, 2 * before.width, 2 * before.width]);
});

test('the shared drawing buffer shrinks when the large figure leaves', async ({ page }) => {
  await keepContexts(page);
  await openHarness(page);
  // The large figure draws alone first, so that the buffer is its size whether the buffer grows to the largest view
  // (frames copied) or is sized to each view as it draws (frames transferred).
  await renderInstances(page, [
    { id: 'big', geometry: 'sphere', width: 1900, props: { controls: false, antialias: false } },
  ]);
  await waitReady(page, 'big');
  const big = await readViewportPixels(page, 'flat', '#big');
  expect(await sharedSizes(page)).toEqual([[big.width, big.height]]);
  await renderInstances(page, [
    { id: 'big', geometry: 'sphere', width: 1900, props: { controls: false, antialias: false } },
    { id: 'small', geometry: 'sphere', width: 500, props: { controls: false, antialias: false } },
  ]);
  await waitReady(page, 'small');
  const small = await readViewportPixels(page, 'flat', '#small');
  expect(big.width).toBeGreaterThan(small.width * 2);
  await renderInstances(page, [
    { id: 'small', geometry: 'sphere', width: 500, props: { controls: false, antialias: false } },
  ]);
  await waitReady(page, 'small');
  await expect.poll(async () => (await sharedSizes(page))[0]).toEqual([small.width, small.height]);
});

test('views moved to the other context by an antialias toggle keep drawing every change', async ({ page }) => {
  await openHarness(page);
  const props = { controls: false, antialias: true, light: { position: [3, 4, 5] } };
  await renderInstances(page, [{ id: 'a', geometry: 'sphere', width: 964, props }]);
  await waitReady(page, 'a');
  await renderInstances(page, [{ id: 'a', geometry: 'sphere', width: 964, props: { ...props, antialias: false } }]);
  await waitReady(page, 'a');
  const before = await Promise.all(
    (['flat', 'gouraud', 'phong'] as const).map((model) => readViewportPixels(page, model, '#a')),
  );
  await renderInstances(page, [
    { id: 'a', geometry: 'sphere', width: 964, props: { ...props, antialias: false, light: { position: [-4, 1, 3] } } },
  ]);
  await waitReady(page, 'a');
  const after = await Promise.all(
    (['flat', 'gouraud', 'phong'] as const).map((model) => readViewportPixels(page, model, '#a')),
  );
  // The canvases themselves, not a fresh capture: each shows the new light.
  const shown = (await shownPictures(page.locator('#a [data-shading] canvas'))).map((picture) =>
    picture.data.reduce((sum, value, index) => (index % 4 === 0 ? sum + value : sum), 0),
  );
  for (const [i, model] of (['flat', 'gouraud', 'phong'] as const).entries()) {
    expect(
      Buffer.compare(Buffer.from(after[i]!.data), Buffer.from(before[i]!.data)),
      `${model} drew the new light`,
    ).not.toBe(0);
    const expected = after[i]!.data.reduce((sum, value, index) => (index % 4 === 0 ? sum + value : sum), 0);
    expect(shown[i], `${model}'s canvas shows what it draws`).toBe(expected);
  }
});
