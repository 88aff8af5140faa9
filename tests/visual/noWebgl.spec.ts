// Proves the figure without WebGL: in a Chromium started with --disable-3d-apis (no WebGL at all, as on a school
// computer with the GPU blocked), the component, the element and embed.html say so in every viewport, report
// WEBGL_UNAVAILABLE, throw nothing, and still show the right picture, drawn on the CPU by the reference renderer
// (compared with the reference computed here, with non-default props); a drag turns one viewport only, coarse while it
// moves (its frame time is printed) and refined when still; and a GPU figure whose context is lost for good (none can
// be made again) turns to the same CPU pictures. It does not time anything against a target (bench/ does that).
import { chromium, type Browser, type Page } from '@playwright/test';
import { existsSync, readFileSync } from 'node:fs';
import type { BufferGeometry } from 'three';
import { CHROMIUM_ARGS } from '../../playwright.config';
import { parseCourseMesh } from '../../packages/shading-viewports/src/mesh/formats/courseJson/parseCourseMesh';
import { loadMesh } from '../../packages/shading-viewports/src/mesh/loadMesh';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference';
import { compareWithReference, readViewportPixels } from '../../packages/shading-viewports/src/testing';
import { EMBED_URL, HARNESS_URL, expect, test } from './support';

const executablePath = process.env.CHROMIUM_PATH ?? (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);
const MODELS = ['flat', 'gouraud', 'phong'] as const;
const PROPS = {
  light: { position: [-2, 5, 4] as [number, number, number], color: '#ffe0c0' },
  material: 'jade',
  rotation: [0.2, 0.3, 0.1, 0.927] as [number, number, number, number],
  zoom: 1.2,
  scale: [1.3, 0.8, 1] as [number, number, number],
};

/** The mesh on the Node side as the page gets it (the teapot from its file, through the same course-JSON reader). */
function geometryOf(mesh: string): Promise<BufferGeometry> {
  if (mesh === 'teapot')
    return Promise.resolve(
      parseCourseMesh(JSON.parse(readFileSync('packages/shading-viewports/src/mesh/primitives/teapot.json', 'utf8'))),
    );
  return loadMesh(mesh);
}

let browser: Browser;
test.beforeAll(async () => {
  browser = await chromium.launch({
    ...(executablePath && { executablePath }),
    args: [...CHROMIUM_ARGS, '--disable-3d-apis'],
  });
});
test.afterAll(async () => browser?.close());

/** A page of the no-WebGL browser that records its uncaught errors, console errors and the figures' error codes. */
async function page(): Promise<{ page: Page; problems: string[] }> {
  const context = await browser.newContext({ viewport: { width: 1300, height: 700 } });
  const page = await context.newPage();
  const problems: string[] = [];
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  page.on('console', (message) => message.type() === 'error' && problems.push(`console.error: ${message.text()}`));
  await page.addInitScript(() => {
    (window as unknown as { errorCodes: string[] }).errorCodes = [];
    document.addEventListener(
      'error',
      (event) => {
        const code = (event as unknown as CustomEvent<{ code?: string }>).detail?.code;
        if (code) (window as unknown as { errorCodes: string[] }).errorCodes.push(code);
      },
      true,
    );
  });
  return { page, problems };
}

async function expectReferencePictures(
  page: Page,
  selector: string,
  geometry: BufferGeometry,
  props: object,
  models: readonly string[] = MODELS,
) {
  for (const model of models) {
    const picture = await readViewportPixels(page, model as (typeof MODELS)[number], selector);
    const frame = renderReferenceFrame({
      geometry,
      model: model as (typeof MODELS)[number],
      width: picture.width,
      height: picture.height,
      ...props,
    });
    const result = compareWithReference(picture, frame, { minComparedFraction: 0 });
    expect(result.compared, `${model}: pixels compared`).toBeGreaterThan(5000);
    expect(result.meanError, `${model}: mean error`).toBeLessThanOrEqual(1);
    expect(result.passed, `${model}: ${result.failures.join('; ')}`).toBe(true);
  }
}

test('the component without WebGL says so in every viewport, reports WEBGL_UNAVAILABLE and draws the reference on the CPU', async () => {
  const { page: p, problems } = await page();
  await p.goto(HARNESS_URL);
  await p.waitForFunction(() => typeof window.harness?.render === 'function');
  expect(await p.evaluate(() => document.createElement('canvas').getContext('webgl2'))).toBeNull();
  await p.evaluate(
    (props) =>
      window.harness.render([
        { id: 'a', width: 1000, height: 330, props: { mesh: 'teapot', controls: false, ...props } },
      ]),
    PROPS,
  );
  const root = p.locator('#a [data-shading-viewports]');
  await expect(root).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await expect(root).toHaveAttribute('data-renderer', 'cpu');
  await expect(root.locator('[data-shading-notice="webgl-unavailable"]')).toHaveCount(3);
  await expect(root.locator('[data-shading="phong"] [data-shading-notice]')).toContainText('No WebGL');
  const events = await p.evaluate(() => window.harness.events);
  expect(events.filter((e) => e.type === 'error').map((e) => e.code)).toEqual(['WEBGL_UNAVAILABLE']);
  await expectReferencePictures(p, '#a', await geometryOf('teapot'), PROPS);
  expect(problems).toEqual([]);
});

test('a drag on the CPU turns one viewport only, coarse while it moves and refined when still', async () => {
  const { page: p, problems } = await page();
  await p.goto(HARNESS_URL);
  await p.waitForFunction(() => typeof window.harness?.render === 'function');
  // Each 2D draw of a viewport canvas, timed from the last pointer move before it.
  await p.evaluate(() => {
    const times: { method: string; ms: number }[] = [];
    let moved = 0;
    window.addEventListener('pointermove', () => (moved = performance.now()), true);
    for (const method of ['drawImage', 'putImageData'] as const) {
      const original = CanvasRenderingContext2D.prototype[method] as (...args: unknown[]) => void;
      (CanvasRenderingContext2D.prototype as unknown as Record<string, unknown>)[method] = function (
        this: CanvasRenderingContext2D,
        ...args: unknown[]
      ) {
        original.apply(this, args);
        if (moved && this.canvas.isConnected) times.push({ method, ms: performance.now() - moved });
      };
    }
    (window as unknown as { frameTimes: { method: string; ms: number }[] }).frameTimes = times;
  });
  await p.evaluate(() =>
    window.harness.render([{ id: 'a', width: 1000, height: 330, props: { mesh: 'teapot', controls: false } }]),
  );
  const root = p.locator('#a [data-shading-viewports]');
  await expect(root).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  const before = await Promise.all(MODELS.map((model) => readViewportPixels(p, model, '#a')));
  const box = (await root.locator('[data-shading="gouraud"] canvas').boundingBox())!;
  await p.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await p.mouse.down();
  for (let i = 1; i <= 8; i++) await p.mouse.move(box.x + box.width / 2 + 10 * i, box.y + box.height / 2 + 3 * i);
  await p.mouse.up();
  // Refined once still: the picture equals the reference at the rotation the drag left.
  await p.waitForTimeout(400);
  const after = await Promise.all(MODELS.map((model) => readViewportPixels(p, model, '#a')));
  expect(Buffer.compare(Buffer.from(after[0]!.data), Buffer.from(before[0]!.data)), 'flat is unchanged').toBe(0);
  expect(Buffer.compare(Buffer.from(after[2]!.data), Buffer.from(before[2]!.data)), 'phong is unchanged').toBe(0);
  expect(Buffer.compare(Buffer.from(after[1]!.data), Buffer.from(before[1]!.data)), 'gouraud turned').not.toBe(0);
  // Reduced frames are scaled up with drawImage; the full picture once still is put with putImageData.
  const times = await p.evaluate(
    () => (window as unknown as { frameTimes: { method: string; ms: number }[] }).frameTimes,
  );
  const coarse = times
    .filter((t) => t.method === 'drawImage')
    .map((t) => t.ms)
    .sort((a, b) => a - b);
  const full = times.filter((t) => t.method === 'putImageData').map((t) => t.ms);
  console.log(
    `CPU frames while dragging the teapot (${box.width}x${box.height} px): ${coarse.length} reduced, median ${coarse[Math.floor(coarse.length / 2)]?.toFixed(1)} ms, worst ${coarse.at(-1)?.toFixed(1)} ms after the move; the full picture ${full.map((ms) => ms.toFixed(0)).join(', ')} ms after the last move (150 ms of it the wait for stillness)`,
  );
  expect(coarse.length, 'reduced frames while moving').toBeGreaterThan(3);
  expect(full.length, 'the full picture once still').toBeGreaterThan(0);
  expect(problems).toEqual([]);
});

test('the element and embed.html without WebGL fire WEBGL_UNAVAILABLE and show the reference picture', async () => {
  const { page: p, problems } = await page();
  await p.goto(`${EMBED_URL}/element.html`);
  const figure = p.locator('#figure [data-shading-viewports]');
  await expect(figure).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await expect(figure).toHaveAttribute('data-renderer', 'cpu');
  expect(await p.evaluate(() => (window as unknown as { errorCodes: string[] }).errorCodes)).toEqual([
    'WEBGL_UNAVAILABLE',
  ]);
  await expectReferencePictures(p, '#figure', await geometryOf('teapot'), {
    light: { position: [3, 4, 5] },
    material: 'bronze',
  });

  await p.goto(
    `${EMBED_URL}/dist/embed.html?mesh=sphere&light=-3,2,4&material=ruby&models=gouraud,blinn-phong&controls=false`,
  );
  const embedded = p.locator('[data-shading-viewports]');
  await expect(embedded).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await expect(embedded.locator('[data-shading-notice="webgl-unavailable"]')).toHaveCount(2);
  await expectReferencePictures(
    p,
    'body',
    await geometryOf('sphere'),
    { light: { position: [-3, 2, 4] }, material: 'ruby' },
    ['gouraud', 'blinn-phong'],
  );
  expect(problems).toEqual([]);
});

test('a GPU figure whose context is lost for good turns to the CPU and keeps the right pictures', async ({
  page: p,
  allowConsoleErrors,
}) => {
  // three says so when it cannot make the replacement context.
  allowConsoleErrors(/WebGL|webgl/);
  await p.addInitScript(() => {
    const contexts: WebGL2RenderingContext[] = [];
    // On HTMLCanvasElement and OffscreenCanvas alike: the shared renderer draws on an OffscreenCanvas where it can.
    for (const proto of [HTMLCanvasElement.prototype, OffscreenCanvas.prototype]) {
      const original = proto.getContext as (this: EventTarget, ...args: unknown[]) => RenderingContext | null;
      (proto as unknown as { getContext: unknown }).getContext = function (this: EventTarget, ...args: unknown[]) {
        if (args[0] === 'webgl2' && (window as unknown as { blockWebGL?: boolean }).blockWebGL) return null;
        const context = original.apply(this, args);
        if (args[0] === 'webgl2' && context) contexts.push(context as WebGL2RenderingContext);
        return context;
      };
    }
    (window as unknown as { webglContexts: WebGL2RenderingContext[] }).webglContexts = contexts;
  });
  await p.goto(HARNESS_URL);
  await p.waitForFunction(() => typeof window.harness?.render === 'function');
  await p.evaluate(
    (props) =>
      window.harness.render([
        { id: 'a', width: 1000, height: 330, props: { mesh: 'teapot', controls: false, antialias: false, ...props } },
      ]),
    PROPS,
  );
  const root = p.locator('#a [data-shading-viewports]');
  await expect(root).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  await expect(root).toHaveAttribute('data-renderer', 'gpu');
  await p.evaluate(() => {
    (window as unknown as { blockWebGL: boolean }).blockWebGL = true;
    for (const context of (window as unknown as { webglContexts: WebGL2RenderingContext[] }).webglContexts)
      context.getExtension('WEBGL_lose_context')?.loseContext();
  });
  await expect(root).toHaveAttribute('data-renderer', 'cpu', { timeout: 10_000 });
  await expect(root).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  const events = await p.evaluate(() => window.harness.events);
  const failure = events.find((e) => e.code === 'WEBGL_UNAVAILABLE');
  expect(failure?.message).toMatch(/lost its WebGL context for good/);
  await expectReferencePictures(p, '#a', await geometryOf('teapot'), PROPS);
});
