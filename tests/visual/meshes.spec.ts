// Proves the mesh features in a real browser: the teapot in all three render modes, a file dropped on the demo, a
// large mesh showing download progress and parsing in a worker, and built-in names. The loaders' correctness on
// each format and every error code are unit-tested (tests/unit/mesh), not here.
import { readFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { TorusGeometry } from 'three';
import { canvasOf, countDifferent, DEMO_URL, expect, expectShaded, openHarness, pixelsOf, renderInstances, test, waitReady, type Pixels } from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;

/** Pixels that are not the background colour. */
function covered(image: Pixels, background: [number, number, number] = [38, 38, 38]): number {
  let count = 0;
  for (let i = 0; i < image.data.length; i += 4) {
    if (Math.abs(image.data[i]! - background[0]) + Math.abs(image.data[i + 1]! - background[1]) + Math.abs(image.data[i + 2]! - background[2]) > 6) count++;
  }
  return count;
}

test('the teapot in triangles, lines and points mode, in every model', async ({ page }) => {
  await openHarness(page);
  const coverage: Record<string, number[]> = {};
  const images: Record<string, Pixels[]> = {};
  for (const mode of ['triangles', 'lines', 'points'] as const) {
    await renderInstances(page, [{ id: 'a', width: 964, props: { mesh: 'teapot', mode, antialias: false, controls: false } }]);
    await waitReady(page, 'a');
    images[mode] = [];
    coverage[mode] = [];
    for (const model of MODELS) {
      const image = await pixelsOf(canvasOf(page, 'a', model));
      expectShaded(image, `${mode} ${model}`);
      images[mode]!.push(image);
      coverage[mode]!.push(covered(image));
    }
  }
  for (let m = 0; m < 3; m++) {
    // Lines leave the inside of the triangles empty, points even more so.
    expect(coverage.lines![m]!, `${MODELS[m]}: lines cover less than triangles`).toBeLessThan(coverage.triangles![m]! * 0.8);
    expect(coverage.points![m]!, `${MODELS[m]}: points cover less than lines`).toBeLessThan(coverage.lines![m]!);
    expect(coverage.points![m]!, `${MODELS[m]}: points are visible`).toBeGreaterThan(500);
  }
  // In lines mode the models still differ (Gouraud colours the vertices, Phong lights each pixel).
  expect(countDifferent(images.lines![1]!, images.lines![2]!, 2)).toBeGreaterThan(50);
});

test('built-in names load, and an unknown name lists the names', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [
    { id: 'a', width: 964, props: { mesh: 'torus', controls: false } },
    { id: 'b', width: 964, props: { mesh: 'spehre', controls: false } },
  ]);
  await waitReady(page, 'a');
  expectShaded(await pixelsOf(canvasOf(page, 'a', 'phong')), 'torus');
  await expect(page.locator('#b [role="alert"]')).toContainText('"spehre"');
  await expect(page.locator('#b [role="alert"]')).toContainText('"hollow-cylinder"');
});

test('a file dropped on the demo replaces the mesh', async ({ page }) => {
  await page.goto(DEMO_URL);
  await expect(page.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const before = await pixelsOf(page.locator('[data-shading="phong"] canvas'));
  const obj = readFileSync(new URL('../fixtures/meshes/cube-quads.obj', import.meta.url), 'utf8');
  const dataTransfer = await page.evaluateHandle((text) => {
    const transfer = new DataTransfer();
    transfer.items.add(new File([text], 'cube-quads.obj', { type: 'text/plain' }));
    return transfer;
  }, obj);
  await page.dispatchEvent('main', 'dragover', { dataTransfer });
  await page.dispatchEvent('main', 'drop', { dataTransfer });
  await expect(page.getByLabel('Mesh', { exact: true })).toHaveValue('');
  await expect(page.locator('#mesh option:checked')).toHaveText('cube-quads.obj');
  await expect(page.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const after = await pixelsOf(page.locator('[data-shading="phong"] canvas'));
  expectShaded(after, 'dropped cube');
  expect(countDifferent(before, after, 2)).toBeGreaterThan(1000);
});

test.describe('a large mesh', () => {
  let server: Server;
  let url: string;
  let size = 0;

  test.beforeAll(async () => {
    // About 3 MB of course JSON, sent slowly in chunks with a Content-Length, so progress can be seen.
    const torus = new TorusGeometry(1, 0.4, 120, 240);
    const round = (values: ArrayLike<number>) => Array.from(values, (v) => Math.round(v * 1e5) / 1e5);
    const body = Buffer.from(
      JSON.stringify({
        vertexPositions: round(torus.getAttribute('position').array),
        vertexNormals: round(torus.getAttribute('normal').array),
        indices: Array.from(torus.getIndex()!.array),
      }),
    );
    size = body.length;
    server = createServer((request, response) => {
      response.writeHead(200, { 'Content-Type': 'application/json', 'Content-Length': body.length, 'Access-Control-Allow-Origin': '*' });
      let offset = 0;
      const step = () => {
        if (offset >= body.length) return void response.end();
        response.write(body.subarray(offset, offset + 128 * 1024));
        offset += 128 * 1024;
        setTimeout(step, 40);
      };
      step();
    });
    await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
    url = `http://127.0.0.1:${(server.address() as AddressInfo).port}/torus.json`;
  });
  test.afterAll(() => new Promise<void>((resolve) => server.close(() => resolve())));

  test('shows download progress inside the instance, parses in a worker, then renders', async ({ page }) => {
    expect(size).toBeGreaterThan(1_000_000);
    await page.addInitScript(() => {
      // Count workers the page starts.
      const Original = window.Worker;
      (window as unknown as { workersStarted: number }).workersStarted = 0;
      window.Worker = class extends Original {
        constructor(...args: ConstructorParameters<typeof Worker>) {
          super(...args);
          (window as unknown as { workersStarted: number }).workersStarted++;
        }
      };
    });
    await openHarness(page);
    await renderInstances(page, [{ id: 'a', width: 964, props: { mesh: url, controls: false } }]);
    const progress = page.locator('#a [data-shading-progress]');
    await expect(progress).toContainText(/Downloading mesh: \d+\.\d MB of \d+\.\d MB \(\d+ %\)/);
    await waitReady(page, 'a');
    await expect(progress).toHaveCount(0);
    expect(await page.evaluate(() => (window as unknown as { workersStarted: number }).workersStarted)).toBeGreaterThanOrEqual(1);
    for (const model of MODELS) expectShaded(await pixelsOf(canvasOf(page, 'a', model)), model);
  });
});
