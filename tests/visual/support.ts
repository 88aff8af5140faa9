// Shared helpers of the Playwright suite: a `test` that fails on any console error, the harness driver, and PNG
// pixel access. Nothing here asserts pixels by itself.
import { test as base, expect, type Locator, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import type { HarnessInstance } from './harness/src/harnessTypes';

export { expect };
export const DEMO_URL = `http://127.0.0.1:${process.env.SV_DEMO_PORT ?? 5173}`;
export const HARNESS_URL = `http://127.0.0.1:${process.env.SV_HARNESS_PORT ?? 5174}`;
export const EMBED_URL = `http://127.0.0.1:${process.env.SV_EMBED_PORT ?? 5175}`;
/** The same static files on another origin: the course site (an LMS) that frames embed.html. */
export const EMBED_PARENT_URL = `http://127.0.0.1:${process.env.SV_EMBED_PARENT_PORT ?? Number(process.env.SV_EMBED_PORT ?? 5175) + 1}`;

/** A test whose page must log no console error and throw no uncaught exception, except messages it allows. */
export const test = base.extend<{ allowConsoleErrors: (pattern: RegExp) => void }>({
  allowConsoleErrors: [
    async ({ page }, use) => {
      const allowed: RegExp[] = [];
      const problems: string[] = [];
      page.on('console', (message) => {
        if (message.type() === 'error' && !allowed.some((p) => p.test(message.text())))
          problems.push(`console.error: ${message.text()}`);
      });
      page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
      await use((pattern) => allowed.push(pattern));
      expect(problems, 'the page logged errors').toEqual([]);
    },
    { auto: true },
  ],
});

/** An RGBA image decoded from a PNG. */
export interface Pixels {
  width: number;
  height: number;
  data: Buffer;
}

/** Screenshot of one element as pixels (device scale factor 1, so one pixel per canvas pixel). */
export async function pixelsOf(locator: Locator): Promise<Pixels> {
  const png = PNG.sync.read(await locator.screenshot({ animations: 'disabled', caret: 'hide' }));
  return { width: png.width, height: png.height, data: png.data };
}

/** RGB of pixel (x, y). */
export function rgbAt(image: Pixels, x: number, y: number): [number, number, number] {
  const i = (y * image.width + x) * 4;
  return [image.data[i] as number, image.data[i + 1] as number, image.data[i + 2] as number];
}

/**
 * How many pixels differ by more than `tolerance` in some channel, over the area both images cover (viewports of one
 * instance can differ by a pixel in width when the container does not divide evenly).
 */
export function countDifferent(a: Pixels, b: Pixels, tolerance = 0): number {
  const width = Math.min(a.width, b.width);
  const height = Math.min(a.height, b.height);
  let count = 0;
  for (let p = 0; p < width * height; p++) {
    const i = (Math.floor(p / width) * a.width + (p % width)) * 4;
    const j = (Math.floor(p / width) * b.width + (p % width)) * 4;
    if (
      Math.abs((a.data[i] as number) - (b.data[j] as number)) > tolerance ||
      Math.abs((a.data[i + 1] as number) - (b.data[j + 1] as number)) > tolerance ||
      Math.abs((a.data[i + 2] as number) - (b.data[j + 2] as number)) > tolerance
    ) {
      count++;
    }
  }
  return count;
}

/** Number of distinct colours; a canvas with one colour rendered nothing. */
export function distinctColours(image: Pixels): number {
  const seen = new Set<number>();
  for (let i = 0; i < image.data.length; i += 4) {
    seen.add(((image.data[i] as number) << 16) | ((image.data[i + 1] as number) << 8) | (image.data[i + 2] as number));
  }
  return seen.size;
}

/** Fails unless the image has many colours (a rendered, shaded mesh, not a flat clear colour). */
export function expectShaded(image: Pixels, what: string) {
  expect(distinctColours(image), `${what} shows a single flat colour: nothing was drawn`).toBeGreaterThan(50);
}

/** Opens the harness page. */
export async function openHarness(page: Page) {
  await page.goto(HARNESS_URL);
  await page.waitForFunction(() => typeof window.harness?.render === 'function');
}

/** Renders instances synchronously (one React commit) and returns each root's `data-ready` right after it. */
export async function renderInstances(
  page: Page,
  instances: HarnessInstance[],
): Promise<Record<string, string | null>> {
  return page.evaluate((list) => {
    window.harness.render(list);
    return Object.fromEntries(
      list.map((instance) => [
        instance.id,
        document.querySelector(`#${instance.id} [data-shading-viewports]`)?.getAttribute('data-ready') ?? null,
      ]),
    );
  }, instances);
}

/** The root element of instance `id`. */
export function instanceRoot(page: Page, id: string): Locator {
  return page.locator(`#${id} [data-shading-viewports]`);
}

/** Waits until instance `id` says every canvas shows its current props. */
export async function waitReady(page: Page, id: string) {
  await expect(instanceRoot(page, id)).toHaveAttribute('data-ready', 'true');
}

/** The canvas of viewport `model` of instance `id`. */
export function canvasOf(page: Page, id: string, model: string, nth = 0): Locator {
  return page.locator(`#${id} [data-shading="${model}"]`).nth(nth).locator('canvas');
}

/** What a canvas on the page shows: its size, RGBA top row first, and the kind of context it has. */
export interface ShownPicture {
  width: number;
  height: number;
  data: number[];
  /** '2d' (frames copied into it, or drawn on the CPU) or 'bitmaprenderer' (frames transferred to it). */
  context: '2d' | 'bitmaprenderer';
}

/**
 * The pictures the canvases of `locator` show, each drawn into a 2D canvas of the test's own and read there (the same
 * whatever context the canvas has). Call it on canvases that have drawn: asking one for its 2D context then creates
 * none (it returns the canvas's own, or null beside a bitmaprenderer).
 */
export function shownPictures(locator: Locator): Promise<ShownPicture[]> {
  return locator.evaluateAll((canvases) =>
    canvases.map((c) => {
      const canvas = c as HTMLCanvasElement;
      const copy = document.createElement('canvas');
      copy.width = canvas.width;
      copy.height = canvas.height;
      const context = copy.getContext('2d')!;
      context.drawImage(canvas, 0, 0);
      const data = Array.from(context.getImageData(0, 0, canvas.width, canvas.height).data);
      return {
        width: canvas.width,
        height: canvas.height,
        data,
        context: canvas.getContext('2d') ? ('2d' as const) : ('bitmaprenderer' as const),
      };
    }),
  );
}

/** Events (onReady / onError) the harness has recorded. */
export async function harnessEvents(page: Page) {
  return page.evaluate(() => window.harness.events.slice());
}
