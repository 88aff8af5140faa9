// Proves dist/embed.html as an LMS page uses it: framed with sandbox="allow-scripts allow-same-origin" by a page of
// another origin, it shows exactly what its URL parameters say (pixels of every viewport equal the lighting equation
// for the URL's light and material), fills the frame, resolves a relative mesh URL against itself, shows errors in the
// frame and posts `ready` / `error` messages to the parent. It does not test a real LMS's sanitiser.
import type { Page } from '@playwright/test';
import { MATERIAL_PRESETS } from '../../packages/shading-viewports/src/core/materialPresets';
import { parseColor } from '../../packages/shading-viewports/src/core/parseColor';
import { createPrimitive } from '../../packages/shading-viewports/src/mesh/primitives/createPrimitive';
import { expectedPixel } from '../oracles/expectedPixel';
import { EMBED_PARENT_URL, EMBED_URL, expect, expectShaded, pixelsOf, rgbAt, test } from './support';

type Message = { origin: string; data: { source?: string; type?: string; code?: string; message?: string } };

/** Opens the LMS page (other origin) framing embed.html with these URL parameters, in a frame of this size. */
async function openFramed(page: Page, query: string, size = { width: 964, height: 320 }) {
  const src = `${EMBED_URL}/dist/embed.html?${query}`;
  await page.goto(
    `${EMBED_PARENT_URL}/lms.html?src=${encodeURIComponent(src)}&width=${size.width}&height=${size.height}`,
  );
  return page.frameLocator('iframe');
}

const messagesOf = (page: Page) => page.evaluate(() => (window as unknown as { messages: Message[] }).messages);

const MODELS = ['flat', 'gouraud', 'phong'] as const;
// Sample points as fractions of the canvas: the centre and a ring around it, all on the sphere.
const SAMPLES: Array<[number, number]> = [
  [0.5, 0.5],
  [0.42, 0.45],
  [0.58, 0.45],
  [0.45, 0.6],
  [0.56, 0.57],
];

test('in a sandboxed iframe on another origin: the pixels are the lighting equation of the URL’s light and material', async ({
  page,
}) => {
  const light: [number, number, number] = [-2, 3, 4];
  const lightColor = '#ffe0c0';
  const material = MATERIAL_PRESETS.jade;
  const query = `mesh=sphere&light=${light.join(',')}&light-color=${encodeURIComponent(lightColor)}&material=jade&controls=false&antialias=false`;
  const frame = await openFramed(page, query);
  await expect(frame.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  // Another origin, sandboxed as an LMS would: the frame is not the parent's.
  expect(await page.evaluate(() => location.origin)).not.toBe(new URL(EMBED_URL).origin);
  expect(await page.locator('iframe').getAttribute('sandbox')).toBe('allow-scripts allow-same-origin');

  const geometry = await createPrimitive('sphere');
  let checked = 0;
  for (const model of MODELS) {
    const image = await pixelsOf(frame.locator(`[data-shading="${model}"] canvas`));
    // The figure fills the 964 × 320 frame: three 320 px squares and two 2 px gaps.
    expect([image.width, image.height], model).toEqual([320, 320]);
    expectShaded(image, model);
    const expectAt = (x: number, y: number) =>
      expectedPixel({
        geometry,
        model,
        light,
        lightColor: parseColor(lightColor)!,
        material,
        width: image.width,
        height: image.height,
        x,
        y,
      });
    for (const [fx, fy] of SAMPLES) {
      const x = Math.floor(image.width * fx);
      const y = Math.floor(image.height * fy);
      const expected = expectAt(x, y);
      expect(expected, `${model} (${x}, ${y}) should be on the mesh`).not.toBeNull();
      // Flat shading jumps at triangle edges: only judge pixels whose neighbours lie on the same triangle.
      const neighbours = [expectAt(x - 1, y), expectAt(x + 1, y), expectAt(x, y - 1), expectAt(x, y + 1)];
      if (model === 'flat' && neighbours.some((n) => n?.face !== expected!.face)) continue;
      const actual = rgbAt(image, x, y);
      const worst = Math.max(...actual.map((c, i) => Math.abs(c - expected!.rgb[i]!)));
      expect(worst, `${model} at (${x}, ${y}): got ${actual}, the equation gives ${expected!.rgb}`).toBeLessThanOrEqual(
        2,
      );
      checked++;
    }
  }
  expect(checked).toBeGreaterThanOrEqual(12);

  const messages = await messagesOf(page);
  expect(messages.filter((m) => m.data.type === 'ready')).toEqual([
    { origin: new URL(EMBED_URL).origin, data: { source: 'shading-viewports', type: 'ready' } },
  ]);
  expect(messages.filter((m) => m.data.type === 'error')).toEqual([]);
});

test('a relative mesh URL resolves against embed.html; the panel and the figure fill the frame', async ({ page }) => {
  // From dist/embed.html, ../fixtures/… is the test fixture beside dist on the same server.
  const frame = await openFramed(page, 'mesh=../fixtures/meshes/octahedron.course.json&models=gouraud,phong', {
    width: 900,
    height: 400,
  });
  await expect(frame.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  await expect(frame.locator('[data-shading]')).toHaveCount(2);
  for (const model of ['gouraud', 'phong'])
    expectShaded(await pixelsOf(frame.locator(`[data-shading="${model}"] canvas`)), model);
  const root = (await frame.locator('[data-shading-viewports]').boundingBox())!;
  expect([root.width, root.height]).toEqual([900, 400]);
  await expect(frame.getByLabel('light x', { exact: true })).toBeVisible();
});

test('a mesh that fails: the message is in the frame and posted to the parent as an error', async ({ page }) => {
  const frame = await openFramed(page, 'mesh=../fixtures/broken/index-out-of-range.json');
  const alert = frame.locator('[data-shading-viewports] [role="alert"]');
  await expect(alert).toContainText('indices[2] = 7 but the mesh has 3 vertices');
  await expect.poll(async () => (await messagesOf(page)).filter((m) => m.data.type === 'error')).toHaveLength(1);
  const [error] = (await messagesOf(page)).filter((m) => m.data.type === 'error');
  expect(error!.data).toEqual({
    source: 'shading-viewports',
    type: 'error',
    code: 'MESH_INDEX_RANGE',
    message: await alert.textContent(),
  });
});

test('an unknown or unreadable parameter is said in the frame and posted; the figure still renders', async ({
  page,
}) => {
  const frame = await openFramed(page, 'mesh=sphere&lihgt=1,2,3&zoom=big&controls=false');
  await expect(frame.locator('[data-shading-embed-problems]')).toContainText('Unknown URL parameter "lihgt"');
  await expect(frame.locator('[data-shading-attributes]')).toContainText('zoom="big" is not a number');
  await expect(frame.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  expectShaded(await pixelsOf(frame.locator('[data-shading="phong"] canvas')), 'phong');
  const errors = (await messagesOf(page)).filter((m) => m.data.type === 'error');
  expect(errors).toHaveLength(1);
  expect(errors[0]!.data.code).toBe('PROP_INVALID');
  expect(errors[0]!.data.message).toContain('Unknown URL parameter "lihgt"');
  expect(errors[0]!.data.message).toContain('zoom="big" is not a number');
});

test('no mesh parameter: the frame says what to add and posts MESH_EMPTY', async ({ page }) => {
  const frame = await openFramed(page, 'light=1,2,3');
  await expect(frame.locator('[data-shading-embed-problems]')).toContainText('No mesh: add mesh=teapot');
  await expect.poll(async () => (await messagesOf(page)).map((m) => m.data.code)).toEqual(['MESH_EMPTY']);
});
