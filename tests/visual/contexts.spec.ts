// Proves the WebGL lifecycle: when every context of the page is lost for another reason than our own release
// (WEBGL_lose_context, never restored) the viewports are drawn again within a second, and 100 mount/unmount cycles
// leave no buffer or program behind, with at most one context per mount (a shared renderer, not one per viewport).
// Contexts are found from the outside (getContext wrapped before the page runs), never through a viewport's canvas,
// which may be a 2D canvas showing a shared renderer's frame. The many-figures page is in embed.spec.ts.
import type { Page } from '@playwright/test';
import { CAPTURE_EVENT } from '../../packages/shading-viewports/src/core/captureEvent';
import { canvasOf, expect, openHarness, pixelsOf, renderInstances, test, waitReady } from './support';

/** Counts live contexts and, per context, the buffers, programs and textures it still holds. */
async function countWebGl(page: Page) {
  await page.addInitScript(() => {
    type Held = { buffers: number; programs: number; textures: number; lost: boolean };
    const held = new Map<WebGL2RenderingContext, Held>();
    // What each context still held when it was lost: what was never deleted before the canvas went away.
    const atLoss = { buffers: 0, programs: 0, textures: 0 };
    const stats = { created: 0, maxLive: 0, held, atLoss };
    (window as unknown as { webgl: typeof stats }).webgl = stats;
    const liveCount = () => [...held.entries()].filter(([context, h]) => !h.lost && !context.isContextLost()).length;
    // On HTMLCanvasElement and OffscreenCanvas alike: a shared renderer may draw on either.
    const wrapGetContext = (proto: { getContext: unknown }) => {
      const getContext = proto.getContext as (this: EventTarget, k: string, ...r: unknown[]) => unknown;
      proto.getContext = function (this: EventTarget, kind: string, ...rest: unknown[]) {
        const context = getContext.call(this, kind, ...rest);
        if (context instanceof WebGL2RenderingContext && !held.has(context)) {
          stats.created++;
          held.set(context, { buffers: 0, programs: 0, textures: 0, lost: false });
          stats.maxLive = Math.max(stats.maxLive, liveCount());
          this.addEventListener('webglcontextlost', () => {
            const entry = held.get(context)!;
            entry.lost = true;
            atLoss.buffers += entry.buffers;
            atLoss.programs += entry.programs;
            atLoss.textures += entry.textures;
            entry.buffers = entry.programs = entry.textures = 0;
          });
          this.addEventListener('webglcontextrestored', () => {
            held.get(context)!.lost = false;
            stats.maxLive = Math.max(stats.maxLive, liveCount());
          });
        }
        return context;
      };
    };
    wrapGetContext(HTMLCanvasElement.prototype);
    if (typeof OffscreenCanvas !== 'undefined') wrapGetContext(OffscreenCanvas.prototype);
    const wrap = (
      create: keyof WebGL2RenderingContext,
      remove: keyof WebGL2RenderingContext,
      key: 'buffers' | 'programs' | 'textures',
    ) => {
      const proto = WebGL2RenderingContext.prototype as unknown as Record<string, (...args: unknown[]) => unknown>;
      const originalCreate = proto[create]!;
      const originalRemove = proto[remove]!;
      proto[create] = function (this: WebGL2RenderingContext, ...args: unknown[]) {
        const made = originalCreate.apply(this, args);
        const entry = held.get(this);
        if (made && entry) entry[key]++;
        return made;
      };
      proto[remove] = function (this: WebGL2RenderingContext, ...args: unknown[]) {
        const entry = held.get(this);
        if (args[0] && entry && !entry.lost) entry[key]--;
        return originalRemove.apply(this, args);
      };
    };
    wrap('createBuffer', 'deleteBuffer', 'buffers');
    wrap('createProgram', 'deleteProgram', 'programs');
    wrap('createTexture', 'deleteTexture', 'textures');
  });
}

async function webglSummary(page: Page) {
  return page.evaluate(() => {
    type Counts = { buffers: number; programs: number; textures: number };
    const { created, maxLive, held, atLoss } = (
      window as unknown as {
        webgl: {
          created: number;
          maxLive: number;
          atLoss: Counts;
          held: Map<WebGL2RenderingContext, Counts & { lost: boolean }>;
        };
      }
    ).webgl;
    const live = [...held.entries()].filter(([context, h]) => !h.lost && !context.isContextLost());
    const sum = (key: 'buffers' | 'programs' | 'textures') => live.reduce((total, [, h]) => total + h[key], 0);
    return {
      created,
      maxLive,
      live: live.length,
      buffers: sum('buffers'),
      programs: sum('programs'),
      textures: sum('textures'),
      atLoss: { ...atLoss },
    };
  });
}

test('every context of the page lost and never restored: the viewports are drawn again within a second, with the same pictures', async ({
  page,
}) => {
  await countWebGl(page);
  await openHarness(page);
  await renderInstances(page, [{ id: 'a', geometry: 'sphere', width: 964, props: { controls: false } }]);
  await waitReady(page, 'a');
  const before = await Promise.all(['flat', 'gouraud', 'phong'].map((model) => pixelsOf(canvasOf(page, 'a', model))));
  // Lose every context the page holds (a shared renderer's, or each viewport's own), as a GPU reset would, and
  // never restore them: the package must recover by itself. Then, every 50 ms, the page checks whether a live
  // context exists, the root is ready and each viewport draws a shaded picture again when asked (the capture event
  // draws anew, so a picture kept from before the loss does not pass), and says how long that took.
  const recovery = await page.evaluate(async (event) => {
    const { held } = (window as unknown as { webgl: { held: Map<WebGL2RenderingContext, unknown> } }).webgl;
    let lost = 0;
    for (const gl of held.keys()) {
      if (gl.isContextLost()) continue;
      gl.getExtension('WEBGL_lose_context')!.loseContext();
      lost++;
    }
    const lostAt = performance.now();
    const state = () => {
      const live = [...held.keys()].filter((gl) => !gl.isContextLost()).length;
      const ready = document.querySelector('#a [data-shading-viewports]')?.getAttribute('data-ready') === 'true';
      let shaded = 0;
      if (live > 0 && ready) {
        for (const canvas of document.querySelectorAll('#a [data-shading] canvas')) {
          const request: { result?: { data: Uint8ClampedArray } | string } = {};
          canvas.dispatchEvent(new CustomEvent(event, { detail: request }));
          const result = request.result;
          const colours = new Set<number>();
          if (result && typeof result !== 'string') {
            for (let i = 0; i < result.data.length; i += 4)
              colours.add((result.data[i]! << 16) | (result.data[i + 1]! << 8) | result.data[i + 2]!);
          }
          if (colours.size > 50) shaded++;
        }
      }
      return { lost, live: live > 0, ready, shaded };
    };
    for (;;) {
      await new Promise((resolve) => setTimeout(resolve, 50));
      const now = state();
      const ms = Math.round(performance.now() - lostAt);
      if ((now.live && now.ready && now.shaded === 3) || ms > 5000) return { ...now, ms };
    }
  }, CAPTURE_EVENT);
  console.log(`after losing every context: ${JSON.stringify(recovery)}`);
  expect(recovery.lost).toBeGreaterThan(0);
  expect({ ...recovery, ms: undefined }, 'a live context, ready, and three shaded viewports again').toMatchObject({
    live: true,
    ready: true,
    shaded: 3,
  });
  expect(recovery.ms, 'milliseconds from the loss until the viewports are drawn again').toBeLessThanOrEqual(1000);
  await waitReady(page, 'a');
  for (const [i, model] of (['flat', 'gouraud', 'phong'] as const).entries()) {
    await expect(page.locator(`#a [data-shading="${model}"] canvas`)).toHaveCount(1);
    // Drawn again by a new context, the same props give the very same picture.
    expect((await pixelsOf(canvasOf(page, 'a', model))).data.equals(before[i]!.data), `${model} after the loss`).toBe(
      true,
    );
  }
});

test('100 mount/unmount cycles leave no buffers or programs behind, with one context alive at a time', async ({
  page,
}) => {
  test.setTimeout(240_000);
  await countWebGl(page);
  await openHarness(page);
  for (let cycle = 0; cycle < 100; cycle++) {
    await renderInstances(page, [
      {
        id: 'a',
        geometry: cycle % 2 ? 'sphere' : 'cube',
        width: 700,
        props: { controls: cycle % 10 === 0, antialias: false },
      },
    ]);
    await waitReady(page, 'a');
    await renderInstances(page, []);
    await expect(page.locator('[data-shading-viewports]')).toHaveCount(0);
  }
  // A shared renderer may keep its context a little while after the last figure unmounts, but nothing drawn with it:
  // wait until no live context holds a buffer or a program (and the losses of released contexts are reported).
  await expect
    .poll(async () => {
      const { buffers, programs } = await webglSummary(page);
      return { buffers, programs };
    })
    .toEqual({ buffers: 0, programs: 0 });
  const summary = await webglSummary(page);
  console.log(
    `100 cycles: ${summary.created} contexts created, at most ${summary.maxLive} alive at once, ${summary.live} live after; ` +
      `undeleted when their context was lost: ${JSON.stringify(summary.atLoss)}`,
  );
  // One antialias setting here: one context alive at a time. A renderer released after the last figure unmounts and
  // made anew at the next mount creates one per cycle; one context per viewport (300) is what this rules out.
  expect(summary.maxLive, 'contexts alive at once (one shared renderer per antialias setting)').toBeLessThanOrEqual(1);
  expect(summary.created, 'contexts created in 100 cycles: at most one per mount').toBeLessThanOrEqual(100);
  expect(summary.live).toBeLessThanOrEqual(1);
  // Every geometry buffer and shader program was deleted before its context went, or is deleted while it lives on.
  // What may remain per context are the four 1x1 placeholder textures three's WebGLState makes at start-up (2D, cube,
  // 2D array, 3D), which it never deletes; they go with the context.
  expect(summary).toMatchObject({ buffers: 0, programs: 0 });
  expect(summary.textures).toBeLessThanOrEqual(4 * summary.live);
  expect(summary.atLoss).toMatchObject({ buffers: 0, programs: 0 });
  expect(summary.atLoss.textures).toBeLessThanOrEqual(4 * summary.created);
});
