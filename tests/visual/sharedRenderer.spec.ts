// Proves that one shared renderer draws every viewport of a page: galleries and walls of figures all on one screen
// are all shaded with at most 2 WebGL contexts (one per antialias setting), a mesh is uploaded once per figure (once
// per page for one mesh source), nothing is left behind after the last unmount, a lost shared context comes back
// within a second, and a page of figures prints nothing to the console. Contexts and buffers are counted from outside
// the package (tests/visual/webglRecorder.ts); it does not prove how the shared canvas is copied to the cells.
import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { MATERIAL_PRESET_NAMES } from '../../packages/shading-viewports/src/core/materialPresets';
import { CAPTURE_EVENT } from '../../packages/shading-viewports/src/core/captureEvent';
import { createPrimitive } from '../../packages/shading-viewports/src/mesh/primitives/createPrimitive';
import { parseCourseMesh } from '../../packages/shading-viewports/src/mesh/formats/courseJson/parseCourseMesh';
import { seededRandom } from '../oracles/seededRandom';
import {
  canvasOf,
  countDifferent,
  EMBED_URL,
  expect,
  expectShaded,
  openHarness,
  pixelsOf,
  renderInstances,
  test,
  waitReady,
  type Pixels,
} from './support';
import { loseAndRestoreContexts, recordWebGl, webglSummary } from './webglRecorder';
import type { HarnessInstance } from './harness/src/harnessTypes';

/** One `<shading-viewports>` of a generated page: its attributes. */
type Figure = Record<string, string>;

/**
 * Serves a plain HTML page of standalone elements at EMBED_URL/generated/<name>.html (the package's script comes from
 * the embed server's /dist, as on a course website), laid out as a grid of `columns` columns, and opens it.
 */
async function openFigurePage(
  page: Page,
  name: string,
  figures: Figure[],
  layout: { columns: number; width: number; gap: number },
) {
  const attribute = (value: string) => value.replace(/&/g, '&amp;').replace(/"/g, '&quot;');
  const tags = figures
    .map((figure, i) => {
      const attributes = Object.entries({ id: `f${i + 1}`, ...figure }).map(
        ([key, value]) => `${key}="${attribute(value)}"`,
      );
      return `<shading-viewports ${attributes.join(' ')}></shading-viewports>`;
    })
    .join('\n    ');
  const html = `<!doctype html>
<html lang="en">
  <head>
    <meta charset="utf-8" />
    <link rel="icon" href="data:," />
    <title>${name}</title>
    <script type="module" src="/dist/shading-viewports.standalone.js"></script>
    <style>
      body { margin: 0; background: #111; }
      main { display: grid; grid-template-columns: repeat(${layout.columns}, ${layout.width}px); gap: ${layout.gap}px; padding: ${layout.gap}px; }
      shading-viewports { display: block; width: ${layout.width}px; }
    </style>
  </head>
  <body>
  <main>
    ${tags}
  </main>
  </body>
</html>`;
  const url = `${EMBED_URL}/generated/${name}.html`;
  await page.route(url, (route) => route.fulfill({ status: 200, contentType: 'text/html', body: html }));
  await page.goto(url);
}

/** Waits until `count` roots on the page say data-ready="true". */
async function expectAllReady(page: Page, count: number, timeout?: number, soft = false) {
  await (soft ? expect.soft : expect)
    .poll(() => page.evaluate(() => document.querySelectorAll('[data-shading-viewports][data-ready="true"]').length), {
      message: `all ${count} figures reach data-ready`,
      timeout,
    })
    .toBe(count);
}

/** Every viewport cell of the page: one canvas each, and its screenshot is a shaded mesh. Returns the pictures. */
async function expectEveryViewportShaded(page: Page, count: number): Promise<Pixels[]> {
  const cells = page.locator('[data-shading]');
  await expect(cells).toHaveCount(count);
  const pictures: Pixels[] = [];
  for (let i = 0; i < count; i++) {
    const cell = cells.nth(i);
    const what = `viewport ${i + 1} (${await cell.getAttribute('data-shading')}) of ${await cell.evaluate((e) => e.closest('shading-viewports')?.id)}`;
    await expect(cell.locator('canvas'), `${what} has exactly one canvas`).toHaveCount(1);
    await expect(cell.locator('img'), `${what} shows its canvas, not a still`).toHaveCount(0);
    const picture = await pixelsOf(cell.locator('canvas'));
    expectShaded(picture, what);
    pictures.push(picture);
  }
  return pictures;
}

/** Fails when more than 2 WebGL contexts were created, or more than one per antialias setting is alive. */
async function expectAtMostTwoContexts(page: Page) {
  const summary = await webglSummary(page);
  console.log(`${summary.created} WebGL contexts created, at most ${summary.maxLive} alive at once`);
  expect
    .soft(summary.created, 'WebGL contexts created on the page (one shared renderer per antialias setting)')
    .toBeLessThanOrEqual(2);
  const livePerSetting: Record<string, number> = {};
  for (const context of summary.contexts)
    if (!context.lost)
      livePerSetting[`antialias ${context.antialias}`] = (livePerSetting[`antialias ${context.antialias}`] ?? 0) + 1;
  expect
    .soft(
      Math.max(0, ...Object.values(livePerSetting)),
      `live contexts of one antialias setting (${JSON.stringify(livePerSetting)})`,
    )
    .toBeLessThanOrEqual(1);
}

/** Bytes of one upload of a built-in mesh: positions and normals (float32) and the index, as built from its name. */
async function meshBytes(name: string): Promise<number> {
  // The teapot is the course file; Node reads it here (createPrimitive's JSON import is for bundlers).
  const geometry =
    name === 'teapot'
      ? parseCourseMesh(
          JSON.parse(
            readFileSync(
              new URL('../../packages/shading-viewports/src/mesh/primitives/teapot.json', import.meta.url),
              'utf8',
            ),
          ),
        )
      : await createPrimitive(name);
  const position = geometry.getAttribute('position');
  const normal = geometry.getAttribute('normal');
  const index = geometry.getIndex();
  const bytes = position.count * 3 * 4 + normal.count * 3 * 4 + (index ? index.array.byteLength : 0);
  geometry.dispose();
  return bytes;
}

/** A light position in front of the mesh, from `random`: x and y in [-5, 5], z in [2, 6]. */
function randomLight(random: () => number): string {
  const around = (span: number) => ((random() * 2 - 1) * span).toFixed(2);
  return `${around(5)},${around(5)},${(2 + random() * 4).toFixed(2)}`;
}

const MESHES = ['teapot', 'sphere', 'torus', 'sphere-low', 'cylinder', 'hollow-cylinder'];

/** The wall: 8 three-view figures, 2 columns of 950 px (viewports of about 315 px), all on a 1920 × 1340 screen. */
function wallFigures(): Figure[] {
  const random = seededRandom(20261213);
  return Array.from({ length: 8 }, (_, i) => ({
    mesh: MESHES[i % MESHES.length]!,
    material: MATERIAL_PRESET_NAMES[(i * 5) % MATERIAL_PRESET_NAMES.length]!,
    light: randomLight(random),
    controls: 'false',
  }));
}
const WALL_LAYOUT = { columns: 2, width: 950, gap: 6 };

test.describe('one shared renderer for every viewport of the page', () => {
  test.setTimeout(180_000);

  test('gallery: one figure per material preset, all on one screen, each shaded in its own material, with at most 2 contexts', async ({
    page,
  }) => {
    const messages: string[] = [];
    page.on('console', (message) => messages.push(message.text()));
    await recordWebGl(page);
    await page.setViewportSize({ width: 1280, height: 900 });
    const random = seededRandom(18);
    const light = randomLight(random);
    // The same mesh and light everywhere, so that only the material differs between figures.
    const figures = MATERIAL_PRESET_NAMES.map((material) => ({
      mesh: 'sphere',
      models: 'phong',
      material,
      light,
      controls: 'false',
    }));
    await openFigurePage(page, 'gallery', figures, { columns: 6, width: 200, gap: 8 });
    // All on one screen: no figure may be off screen and wait to be scrolled to.
    for (let i = 0; i < figures.length; i++) await expect(page.locator(`#f${i + 1}`)).toBeInViewport({ ratio: 1 });

    // Soft, so that the context count and the console are reported too when some figures never get drawn.
    await expectAllReady(page, figures.length, undefined, true);
    await expectAtMostTwoContexts(page);
    expect.soft(messages.filter((m) => /too many active webgl contexts/i.test(m))).toEqual([]);
    const pictures = await expectEveryViewportShaded(page, figures.length);
    // Each shows its own material: every two presets differ in many pixels.
    for (let a = 0; a < pictures.length; a++) {
      for (let b = a + 1; b < pictures.length; b++) {
        expect(
          countDifferent(pictures[a]!, pictures[b]!, 2),
          `${MATERIAL_PRESET_NAMES[a]} and ${MATERIAL_PRESET_NAMES[b]} look the same`,
        ).toBeGreaterThan(500);
      }
    }
  });

  test('wall: 8 three-view figures on one 1920 × 1340 screen, all 24 viewports shaded with at most 2 contexts', async ({
    page,
  }) => {
    await recordWebGl(page);
    await page.setViewportSize({ width: 1920, height: 1340 });
    const figures = wallFigures();
    await openFigurePage(page, 'wall', figures, WALL_LAYOUT);
    for (let i = 0; i < figures.length; i++) await expect(page.locator(`#f${i + 1}`)).toBeInViewport({ ratio: 1 });
    const readyAt = await page
      .waitForFunction(
        (count) =>
          document.querySelectorAll('[data-shading-viewports][data-ready="true"]').length === count &&
          performance.now(),
        figures.length,
        { timeout: 45_000, polling: 50 },
      )
      .then((handle) => handle.jsonValue() as Promise<number>)
      .catch(() => null);
    expect.soft(readyAt, 'all 8 figures of the wall reach data-ready').not.toBeNull();
    if (readyAt !== null) console.log(`wall: all 24 viewports ready ${Math.round(readyAt)} ms after navigation`);
    await expectAtMostTwoContexts(page);
    await expectEveryViewportShaded(page, 24);
  });

  test('sixty viewports on one screen: every one shaded, with at most 2 contexts', async ({ page }) => {
    await recordWebGl(page);
    await page.setViewportSize({ width: 1280, height: 900 });
    const random = seededRandom(60);
    const models = ['flat', 'gouraud', 'phong'];
    // Meshes whose flat shading still has many colours at 120 px (a cube's three faces would not).
    const meshes = ['sphere', 'torus', 'teapot'];
    const figures = Array.from({ length: 60 }, (_, i) => ({
      mesh: meshes[Math.floor(i / 3) % meshes.length]!,
      models: models[i % 3]!,
      material: MATERIAL_PRESET_NAMES[i % MATERIAL_PRESET_NAMES.length]!,
      light: randomLight(random),
      controls: 'false',
    }));
    await openFigurePage(page, 'sixty', figures, { columns: 10, width: 120, gap: 6 });
    for (let i = 0; i < figures.length; i++) await expect(page.locator(`#f${i + 1}`)).toBeInViewport({ ratio: 1 });
    await expectAllReady(page, figures.length, 60_000, true);
    await expectAtMostTwoContexts(page);
    await expectEveryViewportShaded(page, 60);
  });

  test('a page of many figures prints nothing at all to the console', async ({ page }) => {
    const printed: string[] = [];
    page.on('console', (message) => printed.push(`${message.type()}: ${message.text()}`));
    page.on('pageerror', (error) => printed.push(`page error: ${error.message}`));
    await recordWebGl(page);
    await page.setViewportSize({ width: 1280, height: 900 });
    const random = seededRandom(4);
    // Few enough figures that today's per-viewport contexts fit the page too: this test is only about the console.
    const figures = Array.from({ length: 5 }, (_, i) => ({
      mesh: MESHES[i % MESHES.length]!,
      material: MATERIAL_PRESET_NAMES[(i * 7) % MATERIAL_PRESET_NAMES.length]!,
      light: randomLight(random),
      controls: i % 2 ? 'false' : 'true',
    }));
    await openFigurePage(page, 'quiet', figures, { columns: 2, width: 600, gap: 8 });
    await expectAllReady(page, figures.length);
    // A drag and a key press: interaction prints nothing either.
    const phong = page.locator('#f2 [data-shading="phong"] canvas');
    const box = (await phong.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 40, box.y + box.height / 2 + 10, { steps: 4 });
    await page.mouse.up();
    await phong.press('ArrowLeft');
    await expectAllReady(page, figures.length);
    expect(printed).toEqual([]);
  });

  test('GPU buffers of the wall: each figure’s mesh is held once, not once per viewport', async ({ page }) => {
    await recordWebGl(page);
    await page.setViewportSize({ width: 1920, height: 1340 });
    const figures = wallFigures();
    let onceEach = 0;
    for (const figure of figures) onceEach += await meshBytes(figure.mesh!);
    await openFigurePage(page, 'wall-buffers', figures, WALL_LAYOUT);
    // Soft: the bytes are judged against all 8 figures' meshes even when some figures never got drawn.
    await expectAllReady(page, figures.length, 45_000, true);
    const summary = await webglSummary(page);
    console.log(
      `wall: ${summary.bufferBytes} bytes in ${summary.buffers} live buffers; one copy of each figure's mesh is ${onceEach} bytes`,
    );
    expect(summary.bufferBytes, 'live buffer bytes against one copy of the mesh per figure').toBeLessThanOrEqual(
      1.5 * onceEach,
    );
    // And the meshes are there at all (a renderer that uploaded nothing would pass the bound above).
    expect(summary.bufferBytes).toBeGreaterThanOrEqual(0.5 * onceEach);
  });

  test('the shared context lost and restored by the browser: every figure is shaded and ready again within a second', async ({
    page,
  }) => {
    await recordWebGl(page);
    await page.setViewportSize({ width: 1280, height: 900 });
    const random = seededRandom(6);
    const figures = ['sphere', 'torus', 'sphere-low', 'teapot'].map((mesh, i) => ({
      mesh,
      material: MATERIAL_PRESET_NAMES[i * 3]!,
      light: randomLight(random),
      controls: 'false',
      // One antialias setting, so one shared context: the second is a second compile of every program, and the second
      // here is about recovering, not about compiling twice on a software GPU.
      antialias: 'false',
    }));
    await openFigurePage(page, 'lost', figures, { columns: 2, width: 620, gap: 8 });
    await expectAllReady(page, figures.length);
    const before = await webglSummary(page);
    expect
      .soft(before.created, 'contexts before the loss: the shared renderers, one per antialias setting')
      .toBeLessThanOrEqual(2);

    const lost = await loseAndRestoreContexts(page, 100);
    expect(lost).toBeGreaterThan(0);
    // From restoreContext on, the page checks every 50 ms whether no recorded context is lost, every root is ready and
    // every viewport draws a shaded picture again when asked (the capture event draws anew: an old picture kept by a
    // canvas would not pass), and says how long that took (or what was still wrong after 5 s).
    const recovery = await page.evaluate(async (event) => {
      const record = (window as unknown as { __webgl: { lostByTest: WebGLRenderingContext[] } }).__webgl;
      const state = () => {
        const stillLost = record.lostByTest.filter((gl) => gl.isContextLost()).length;
        const notReady = [...document.querySelectorAll('[data-shading-viewports]')].filter(
          (root) => root.getAttribute('data-ready') !== 'true',
        ).length;
        let unshaded = 0;
        if (stillLost === 0 && notReady === 0) {
          for (const canvas of document.querySelectorAll('[data-shading] canvas')) {
            const request: { result?: { data: Uint8ClampedArray } | string } = {};
            canvas.dispatchEvent(new CustomEvent(event, { detail: request }));
            const result = request.result;
            const colours = new Set<number>();
            if (result && typeof result !== 'string') {
              for (let i = 0; i < result.data.length; i += 4)
                colours.add((result.data[i]! << 16) | (result.data[i + 1]! << 8) | result.data[i + 2]!);
            }
            if (colours.size <= 50) unshaded++;
          }
        } else {
          unshaded = -1;
        }
        return { stillLost, notReady, unshaded };
      };
      const restoredAt = performance.now();
      for (;;) {
        await new Promise((resolve) => setTimeout(resolve, 50));
        const now = state();
        const ms = Math.round(performance.now() - restoredAt);
        if ((now.stillLost === 0 && now.notReady === 0 && now.unshaded === 0) || ms > 5000) return { ...now, ms };
      }
    }, CAPTURE_EVENT);
    console.log(`after restoreContext: ${JSON.stringify(recovery)}`);
    expect({ ...recovery, ms: undefined }, 'every figure ready and shaded again after the restore').toEqual({
      stillLost: 0,
      notReady: 0,
      unshaded: 0,
      ms: undefined,
    });
    expect(
      recovery.ms,
      'milliseconds from restoreContext until every figure is ready and shaded again',
    ).toBeLessThanOrEqual(1000);
    for (let i = 0; i < figures.length; i++) {
      for (const model of ['flat', 'gouraud', 'phong'])
        await expect(page.locator(`#f${i + 1} [data-shading="${model}"] canvas`)).toHaveCount(1);
    }
    // The restored renderer draws new props too: a new light on every figure changes every picture.
    const phongBefore = await Promise.all(
      figures.map((_, i) => pixelsOf(page.locator(`#f${i + 1} [data-shading="phong"] canvas`))),
    );
    await page.evaluate(() =>
      document.querySelectorAll('shading-viewports').forEach((element) => element.setAttribute('light', '-4,-3,2')),
    );
    await expectAllReady(page, figures.length);
    for (let i = 0; i < figures.length; i++) {
      const after = await pixelsOf(page.locator(`#f${i + 1} [data-shading="phong"] canvas`));
      expectShaded(after, `f${i + 1} phong after the restore`);
      expect(
        countDifferent(phongBefore[i]!, after, 2),
        `f${i + 1} phong follows the new light after the restore`,
      ).toBeGreaterThan(500);
    }
  });

  test('one mesh source, two instances: the mesh is uploaded once, and nothing is left after both unmount', async ({
    page,
  }) => {
    await recordWebGl(page);
    await openHarness(page);
    const once = await meshBytes('teapot');
    await renderInstances(page, [
      { id: 'a', width: 700, props: { mesh: 'teapot', material: 'gold', controls: false } },
      { id: 'b', width: 700, props: { mesh: 'teapot', material: 'jade', controls: false } },
    ]);
    await waitReady(page, 'a');
    await waitReady(page, 'b');
    const shown = await webglSummary(page);
    console.log(
      `two teapots: ${shown.bufferBytes} bytes in ${shown.buffers} live buffers, ${shown.programs} programs; one copy is ${once} bytes`,
    );
    expect
      .soft(shown.bufferBytes, 'live buffer bytes against one copy of the teapot for both instances')
      .toBeLessThanOrEqual(1.5 * once);
    expect.soft(shown.bufferBytes).toBeGreaterThanOrEqual(0.5 * once);
    await expectAtMostTwoContexts(page);

    await renderInstances(page, []);
    await expect(page.locator('[data-shading-viewports]')).toHaveCount(0);
    // The shared renderer may keep its context a little while, but nothing drawn with it.
    await expect
      .poll(
        async () => {
          const { buffers, programs } = await webglSummary(page);
          return { buffers, programs };
        },
        { message: 'live buffers and programs after both instances unmounted', timeout: 3000 },
      )
      .toEqual({ buffers: 0, programs: 0 });
  });
});

test('a change redraws only the viewports of its own instance, and an idle page draws nothing', async ({ page }) => {
  // Every draw call of every context, counted from outside the package.
  await page.addInitScript(() => {
    const counter = { draws: 0 };
    (window as unknown as { drawCalls: typeof counter }).drawCalls = counter;
    const proto = WebGL2RenderingContext.prototype as unknown as Record<string, (...args: unknown[]) => unknown>;
    for (const name of ['drawElements', 'drawArrays', 'drawElementsInstanced', 'drawArraysInstanced']) {
      const original = proto[name]!;
      proto[name] = function (this: WebGL2RenderingContext, ...args: unknown[]) {
        counter.draws++;
        return original.apply(this, args);
      };
    }
  });
  const draws = () => page.evaluate(() => (window as unknown as { drawCalls: { draws: number } }).drawCalls.draws);
  await openHarness(page);
  const instances = (bLight: [number, number, number]): HarnessInstance[] => [
    { id: 'a', geometry: 'sphere', width: 600, props: { controls: false, material: 'gold' } },
    { id: 'b', geometry: 'cube', width: 600, props: { controls: false, light: { position: bLight } } },
  ];
  await renderInstances(page, instances([3, 4, 5]));
  await waitReady(page, 'a');
  await waitReady(page, 'b');
  const settled = await draws();
  await page.waitForTimeout(1500);
  expect(await draws(), 'draws while nothing changes').toBe(settled);

  const before = await pixelsOf(canvasOf(page, 'b', 'phong'));
  const aBefore = await pixelsOf(canvasOf(page, 'a', 'phong'));
  const start = await draws();
  await renderInstances(page, instances([-4, 2, 3]));
  await waitReady(page, 'b');
  await page.waitForTimeout(500);
  // b's three viewports draw their mesh once each; a draws nothing (the captures below draw, so count first).
  expect((await draws()) - start, 'draw calls after changing the light of b only').toBe(3);
  expect(
    countDifferent(before, await pixelsOf(canvasOf(page, 'b', 'phong')), 2),
    'b follows its new light',
  ).toBeGreaterThan(500);
  expect(countDifferent(aBefore, await pixelsOf(canvasOf(page, 'a', 'phong')), 0), 'a keeps its picture').toBe(0);
});

test('a renderer chunk that cannot be fetched is said in every viewport, not left blank', async ({
  page,
  allowConsoleErrors,
}) => {
  allowConsoleErrors(/could not load its renderer|Failed to load resource/);
  const messages: string[] = [];
  page.on('console', (m) => messages.push(m.text()));
  // The harness bundles the package; its renderer chunk is fetched when the first viewport mounts.
  let refused = 0;
  await page.route(/\/renderer-[\w-]+\.js$/, (route) => {
    refused++;
    return route.fulfill({ status: 404, body: 'not here' });
  });
  await openHarness(page);
  await renderInstances(page, [{ id: 'a', geometry: 'sphere', width: 600, props: { controls: false } }]);
  const alerts = page.locator('#a [data-shading] [role="alert"]');
  await expect(alerts).toHaveCount(3);
  await expect(alerts.first()).toContainText('could not load its renderer');
  expect(refused).toBeGreaterThan(0);
  await expect(page.locator('#a [data-shading-viewports]')).toHaveAttribute('data-ready', 'false');
  expect(messages.some((m) => m.includes('could not load its renderer'))).toBe(true);
});
