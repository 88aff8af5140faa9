// Proves the WebGL lifecycle: a context lost for another reason than our own release (WEBGL_lose_context) is back
// within a second, and 100 mount/unmount cycles leave no context, buffer, program or texture behind (counted by
// wrapping the WebGL calls). The many-figures page is in embed.spec.ts.
import type { Page } from '@playwright/test';
import { canvasOf, expect, expectShaded, openHarness, pixelsOf, renderInstances, test, waitReady } from './support';

/** Counts live contexts and, per context, the buffers, programs and textures it still holds. */
async function countWebGl(page: Page) {
  await page.addInitScript(() => {
    type Held = { buffers: number; programs: number; textures: number; lost: boolean };
    const held = new Map<WebGL2RenderingContext, Held>();
    // What each context still held when it was lost: what was never deleted before the canvas went away.
    const atLoss = { buffers: 0, programs: 0, textures: 0 };
    const stats = { created: 0, held, atLoss };
    (window as unknown as { webgl: typeof stats }).webgl = stats;
    const getContext = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, kind: string, ...rest: unknown[]) {
      const context = (getContext as (this: HTMLCanvasElement, k: string, ...r: unknown[]) => RenderingContext | null).call(this, kind, ...rest);
      if (context instanceof WebGL2RenderingContext && !held.has(context)) {
        stats.created++;
        held.set(context, { buffers: 0, programs: 0, textures: 0, lost: false });
        this.addEventListener('webglcontextlost', () => {
          const entry = held.get(context)!;
          entry.lost = true;
          atLoss.buffers += entry.buffers;
          atLoss.programs += entry.programs;
          atLoss.textures += entry.textures;
        });
      }
      return context;
    } as typeof getContext;
    const wrap = (create: keyof WebGL2RenderingContext, remove: keyof WebGL2RenderingContext, key: 'buffers' | 'programs' | 'textures') => {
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
    const { created, held, atLoss } = (window as unknown as { webgl: { created: number; atLoss: Counts; held: Map<WebGL2RenderingContext, Counts & { lost: boolean }> } }).webgl;
    const live = [...held.entries()].filter(([context, h]) => !h.lost && !context.isContextLost());
    const sum = (key: 'buffers' | 'programs' | 'textures') => live.reduce((total, [, h]) => total + h[key], 0);
    return { created, live: live.length, buffers: sum('buffers'), programs: sum('programs'), textures: sum('textures'), atLoss: { ...atLoss } };
  });
}

test('a lost context is restored by itself within a second, and the other viewports keep their pictures', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [{ id: 'a', geometry: 'sphere', width: 964, props: { controls: false } }]);
  await waitReady(page, 'a');
  const flatBefore = await pixelsOf(canvasOf(page, 'a', 'flat'));
  const lostAt = await page.evaluate(() => {
    const canvas = document.querySelector('#a [data-shading="phong"] canvas') as HTMLCanvasElement;
    const gl = canvas.getContext('webgl2')!;
    gl.getExtension('WEBGL_lose_context')!.loseContext();
    return gl.isContextLost() ? performance.now() : -1;
  });
  expect(lostAt).toBeGreaterThan(0);
  await expect
    .poll(
      () =>
        page.evaluate(() => {
          const canvas = document.querySelector('#a [data-shading="phong"] canvas') as HTMLCanvasElement | null;
          return !!canvas && !canvas.getContext('webgl2')!.isContextLost();
        }),
      { timeout: 1000, intervals: [50] },
    )
    .toBe(true);
  await waitReady(page, 'a');
  expectShaded(await pixelsOf(canvasOf(page, 'a', 'phong')), 'restored phong');
  await expect(page.locator('#a [data-shading="phong"] canvas')).toHaveCount(1);
  expect((await pixelsOf(canvasOf(page, 'a', 'flat'))).data.equals(flatBefore.data)).toBe(true);
});

test('100 mount/unmount cycles leave no contexts, buffers, programs or textures behind', async ({ page }) => {
  test.setTimeout(240_000);
  await countWebGl(page);
  await openHarness(page);
  for (let cycle = 0; cycle < 100; cycle++) {
    await renderInstances(page, [{ id: 'a', geometry: cycle % 2 ? 'sphere' : 'cube', width: 700, props: { controls: cycle % 10 === 0, antialias: false } }]);
    await waitReady(page, 'a');
    await renderInstances(page, []);
    await expect(page.locator('canvas')).toHaveCount(0);
  }
  // Contexts are released when r3f unmounts a canvas; wait for the last losses to be reported.
  await expect.poll(async () => (await webglSummary(page)).live).toBe(0);
  const summary = await webglSummary(page);
  console.log(
    `100 cycles: ${summary.created} contexts created, ${summary.live} live after; ` +
      `undeleted when their context was lost: ${JSON.stringify(summary.atLoss)}`,
  );
  expect(summary.created).toBe(300);
  expect(summary).toMatchObject({ live: 0, buffers: 0, programs: 0, textures: 0 });
  // Every geometry buffer and shader program was deleted before its context went. What remains per context are the
  // four 1x1 placeholder textures three's WebGLState makes at start-up (2D, cube, 2D array, 3D), which it never
  // deletes; they go with the context, which r3f releases (forceContextLoss) on unmount.
  expect(summary.atLoss).toEqual({ buffers: 0, programs: 0, textures: 4 * summary.created });
});
