// Proves the mesh features in a real browser: the teapot in all three render modes, a file dropped on the demo, a
// large mesh showing download progress and parsing in a worker, and built-in names; and each kind of real file
// (Draco and meshopt glTF, PLY with per-face data, a point cloud in points mode, several files as one glTF, renamed
// course-JSON keys) loading and showing lit, in the component and the element, judged against the lighting equation
// evaluated in Node on the same file (or its uncompressed twin). The loaders' correctness on each format and every
// error code are unit-tested (tests/unit/mesh), not here.
import { readFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { Matrix3, PerspectiveCamera, TorusGeometry, Vector3, type BufferGeometry } from 'three';
import { phongLighting } from '../../packages/shading-viewports/src/core/lightingEquation';
import { MATERIAL_PRESETS } from '../../packages/shading-viewports/src/core/materialPresets';
import { loadMesh } from '../../packages/shading-viewports/src/mesh/loadMesh';
import type { LoadMeshOptions } from '../../packages/shading-viewports/src/mesh/LoadMeshOptions';
import type { MeshSource } from '../../packages/shading-viewports/src/mesh/MeshSource';
import { expectedPixel } from '../oracles/expectedPixel';
import {
  canvasOf,
  countDifferent,
  DEMO_URL,
  EMBED_URL,
  expect,
  expectShaded,
  harnessEvents,
  openHarness,
  pixelsOf,
  renderInstances,
  rgbAt,
  test,
  waitReady,
  type Pixels,
} from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;

/** Pixels that are not the background colour. */
function covered(image: Pixels, background: [number, number, number] = [38, 38, 38]): number {
  let count = 0;
  for (let i = 0; i < image.data.length; i += 4) {
    if (
      Math.abs(image.data[i]! - background[0]) +
        Math.abs(image.data[i + 1]! - background[1]) +
        Math.abs(image.data[i + 2]! - background[2]) >
      6
    )
      count++;
  }
  return count;
}

test('the teapot in triangles, lines and points mode, in every model', async ({ page }) => {
  await openHarness(page);
  const coverage: Record<string, number[]> = {};
  const images: Record<string, Pixels[]> = {};
  for (const mode of ['triangles', 'lines', 'points'] as const) {
    await renderInstances(page, [
      { id: 'a', width: 964, props: { mesh: 'teapot', mode, antialias: false, controls: false } },
    ]);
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
    expect(coverage.lines![m]!, `${MODELS[m]}: lines cover less than triangles`).toBeLessThan(
      coverage.triangles![m]! * 0.8,
    );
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

test('several files dropped on the demo (a .gltf with its .bin and an image) show the model', async ({ page }) => {
  await page.goto(DEMO_URL);
  await expect(page.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const before = await pixelsOf(page.locator('[data-shading="phong"] canvas'));
  const base64 = (path: string) =>
    readFileSync(new URL(`../fixtures/real/${path}`, import.meta.url)).toString('base64');
  const dataTransfer = await page.evaluateHandle(
    (parts) => {
      const transfer = new DataTransfer();
      for (const [name, data] of parts)
        transfer.items.add(new File([Uint8Array.from(atob(data), (c) => c.charCodeAt(0))], name));
      return transfer;
    },
    [
      ['Box.gltf', base64('Box/Box.gltf')],
      ['Box0.bin', base64('Box/Box0.bin')],
      ['a.png', base64('BoxMetaDraco/Texture0_MeshFeatures.png')],
    ] as [string, string][],
  );
  await page.dispatchEvent('main', 'dragover', { dataTransfer });
  await page.dispatchEvent('main', 'drop', { dataTransfer });
  await expect(page.locator('#mesh option:checked')).toHaveText('Box.gltf (+2 files)');
  await expect(page.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  await expect(page.locator('[data-shading-viewports] [role="alert"]')).toHaveCount(0);
  const after = await pixelsOf(page.locator('[data-shading="phong"] canvas'));
  expectShaded(after, 'dropped glTF');
  expect(countDifferent(before, after, 2)).toBeGreaterThan(1000);
});

test('the file picker of the demo takes several files, and its folder picker a folder', async ({ page }) => {
  await page.goto(DEMO_URL);
  await expect(page.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const folder = new URL('../fixtures/real/BoxMetaDraco/', import.meta.url).pathname;
  await page
    .locator('#file')
    .setInputFiles(['BoxMetaDraco.gltf', 'buffer0.bin', 'Texture0_MeshFeatures.png'].map((f) => folder + f));
  await expect(page.locator('#mesh option:checked')).toHaveText('BoxMetaDraco.gltf (+2 files)');
  await expect(page.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  expectShaded(await pixelsOf(page.locator('[data-shading="phong"] canvas')), 'picked files');
  await page.locator('#folder').setInputFiles(new URL('../fixtures/real/Box/', import.meta.url).pathname);
  await expect(page.locator('#mesh option:checked')).toHaveText('Box.gltf (+1 files)');
  await expect(page.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  await expect(page.locator('[data-shading-viewports] [role="alert"]')).toHaveCount(0);
  expectShaded(await pixelsOf(page.locator('[data-shading="phong"] canvas')), 'picked folder');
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
      response.writeHead(200, {
        'Content-Type': 'application/json',
        'Content-Length': body.length,
        'Access-Control-Allow-Origin': '*',
      });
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
    expect(
      await page.evaluate(() => (window as unknown as { workersStarted: number }).workersStarted),
    ).toBeGreaterThanOrEqual(1);
    for (const model of MODELS) expectShaded(await pixelsOf(canvasOf(page, 'a', model)), model);
  });
});

// ---- Real files: each kind loads and is lit as the lighting equation says -------------------------------------------

const fixture = (path: string): ArrayBuffer => {
  const buffer = readFileSync(new URL(`../fixtures/${path}`, import.meta.url));
  return buffer.buffer.slice(buffer.byteOffset, buffer.byteOffset + buffer.byteLength) as ArrayBuffer;
};
/** The defaults of the component: light at (3, 4, 5), white, gold. */
const LIGHT: [number, number, number] = [3, 4, 5];
const WHITE: [number, number, number] = [1, 1, 1];

/**
 * Compares a canvas with the lighting equation (tests/oracles/expectedPixel.ts) on a grid of pixels whose four
 * neighbours hit the same triangle (edges and silhouettes are left out), for a geometry loaded in Node.
 */
function expectLit(image: Pixels, geometry: BufferGeometry, model: (typeof MODELS)[number], what: string): void {
  expectShaded(image, what);
  const at = (x: number, y: number) =>
    expectedPixel({
      geometry,
      model,
      light: LIGHT,
      lightColor: WHITE,
      material: MATERIAL_PRESETS.gold,
      width: image.width,
      height: image.height,
      x,
      y,
    });
  let checked = 0;
  for (let gy = 1; gy < 16; gy++) {
    for (let gx = 1; gx < 16; gx++) {
      const x = Math.floor((image.width * gx) / 16);
      const y = Math.floor((image.height * gy) / 16);
      const expected = at(x, y);
      if (!expected) continue;
      if ([at(x - 1, y), at(x + 1, y), at(x, y - 1), at(x, y + 1)].some((n) => n?.face !== expected.face)) continue;
      const actual = rgbAt(image, x, y);
      const worst = Math.max(...actual.map((c, i) => Math.abs(c - expected.rgb[i]!)));
      expect(worst, `${what} at (${x}, ${y}): got ${actual}, the equation gives ${expected.rgb}`).toBeLessThanOrEqual(
        3,
      );
      checked++;
    }
  }
  expect(checked, `${what}: pixels judged`).toBeGreaterThanOrEqual(8);
}

async function nodeGeometry(source: MeshSource, options?: LoadMeshOptions): Promise<BufferGeometry> {
  return loadMesh(source, options);
}

const KINDS: { name: string; url: string; oracle: () => Promise<BufferGeometry> }[] = [
  // The Draco file's uncompressed twin (the same Khronos box, from the same folder of the Draco repository) lights the same.
  {
    name: 'Draco GLB (Box_Draco.glb)',
    url: '/real/Box_Draco.glb',
    oracle: () => nodeGeometry(fixture('real/Box.glb')),
  },
  { name: 'meshopt GLB (pirate.glb)', url: '/real/pirate.glb', oracle: () => nodeGeometry(fixture('real/pirate.glb')) },
  {
    name: 'binary PLY with texcoord per face (texturedknot.ply)',
    url: '/real/texturedknot.ply',
    oracle: () => nodeGeometry(fixture('real/texturedknot.ply')),
  },
  {
    name: 'ASCII PLY with texcoord per face (uccello200.ply)',
    url: '/real/uccello200.ply',
    oracle: () => nodeGeometry(fixture('real/uccello200.ply')),
  },
  {
    name: 'binary PLY with texcoord, colour, flags and n-gons per face (knot-vcg-binary.ply)',
    url: '/meshes/knot-vcg-binary.ply',
    oracle: () => nodeGeometry(fixture('meshes/knot-vcg-binary.ply')),
  },
];

for (const kind of KINDS) {
  test(`${kind.name} loads and is lit as the lighting equation says, in every model`, async ({ page }) => {
    await openHarness(page);
    await renderInstances(page, [
      { id: 'a', width: 964, props: { mesh: kind.url, antialias: false, controls: false } },
    ]);
    await waitReady(page, 'a');
    const geometry = await kind.oracle();
    for (const model of MODELS)
      expectLit(await pixelsOf(canvasOf(page, 'a', model)), geometry, model, `${kind.name}, ${model}`);
  });
}

test('a .gltf with its .bin and images given as files (BoxMetaDraco, Draco) equals its uncompressed twin given as files', async ({
  page,
}) => {
  await openHarness(page);
  await page.evaluate(async () => {
    const file = async (url: string, name: string) => new File([await (await fetch(url)).arrayBuffer()], name);
    const files = await Promise.all([
      file('/real/BoxMetaDraco/Texture0_MeshFeatures.png', 'Texture0_MeshFeatures.png'),
      file('/real/BoxMetaDraco/BoxMetaDraco.gltf', 'BoxMetaDraco.gltf'),
      file('/real/BoxMetaDraco/buffer0.bin', 'buffer0.bin'),
      file('/real/BoxMetaDraco/Texture1_MeshFeatures.png', 'Texture1_MeshFeatures.png'),
    ]);
    window.harness.render([{ id: 'a', width: 964, props: { mesh: files, antialias: false, controls: false } }]);
  });
  await waitReady(page, 'a');
  const twin = await nodeGeometry([
    new File([fixture('real/BoxMeta/BoxMeta.gltf')], 'BoxMeta.gltf'),
    new File([fixture('real/BoxMeta/buffer0.bin')], 'buffer0.bin'),
  ]);
  for (const model of MODELS)
    expectLit(await pixelsOf(canvasOf(page, 'a', model)), twin, model, `BoxMetaDraco as files, ${model}`);
});

test('the teapot with its arrays renamed (vertexIndices, vertexTextureCoordinates) looks exactly like the teapot', async ({
  page,
}) => {
  const text = readFileSync(
    new URL('../../packages/shading-viewports/src/mesh/primitives/teapot.json', import.meta.url),
    'utf8',
  );
  const renamed = JSON.parse(
    text.replace('"indices"', '"vertexIndices"').replace('"vertexTextureCoords"', '"vertexTextureCoordinates"'),
  ) as Record<string, unknown>;
  expect(Object.keys(renamed)).toContain('vertexIndices');
  await openHarness(page);
  await renderInstances(page, [
    { id: 'a', width: 964, geometry: 'teapot', props: { antialias: false, controls: false } },
    { id: 'b', width: 964, props: { mesh: renamed, antialias: false, controls: false } },
  ]);
  await waitReady(page, 'a');
  await waitReady(page, 'b');
  for (const model of MODELS) {
    const original = await pixelsOf(canvasOf(page, 'a', model));
    expectShaded(original, `teapot ${model}`);
    expect(countDifferent(original, await pixelsOf(canvasOf(page, 'b', model))), model).toBe(0);
  }
});

/** The colour the equation gives each isolated point of a cloud (no other point within 6 px), and where it lands. */
function expectedPoints(
  geometry: BufferGeometry,
  width: number,
  height: number,
): { x: number; y: number; rgb: number[] }[] {
  geometry.computeBoundingSphere();
  const sphere = geometry.boundingSphere!;
  const camera = new PerspectiveCamera(45, width / height, 0.1, 100);
  camera.position.set(0, 0, 3);
  camera.updateMatrixWorld(true);
  const normalMatrix = new Matrix3().getNormalMatrix(camera.matrixWorldInverse);
  const lightEye = new Vector3(...LIGHT).applyMatrix4(camera.matrixWorldInverse);
  const p = geometry.getAttribute('position');
  const n = geometry.getAttribute('normal');
  const points = Array.from({ length: p.count }, (_, i) => {
    const world = new Vector3(p.getX(i), p.getY(i), p.getZ(i)).sub(sphere.center).divideScalar(sphere.radius);
    const eye = world.clone().applyMatrix4(camera.matrixWorldInverse);
    const ndc = world.clone().project(camera);
    const normal = new Vector3(n.getX(i), n.getY(i), n.getZ(i)).applyMatrix3(normalMatrix).normalize();
    return { x: ((ndc.x + 1) / 2) * width, y: ((1 - ndc.y) / 2) * height, eye, normal };
  });
  return points
    .filter((a) => points.every((b) => b === a || Math.hypot(a.x - b.x, a.y - b.y) > 6))
    .map((a) => ({
      x: Math.floor(a.x),
      y: Math.floor(a.y),
      rgb: phongLighting(
        [a.normal.x, a.normal.y, a.normal.z],
        [a.eye.x, a.eye.y, a.eye.z],
        [lightEye.x, lightEye.y, lightEye.z],
        MATERIAL_PRESETS.gold,
        WHITE,
      ).map((c) => Math.round(c * 255)),
    }));
}

test('a PLY point cloud with normals, loaded with allowPoints, shows in points mode with each point lit by its normal', async ({
  page,
}) => {
  await openHarness(page);
  await page.evaluate(async () => {
    const cloud = await window.harness.loadMesh('/meshes/knot-cloud-normals.ply', { allowPoints: true });
    window.harness.render([
      { id: 'a', width: 964, props: { mesh: cloud, mode: 'points', antialias: false, controls: false } },
    ]);
  });
  await waitReady(page, 'a');
  const geometry = await nodeGeometry(fixture('meshes/knot-cloud-normals.ply'), { allowPoints: true });
  for (const model of MODELS) {
    const image = await pixelsOf(canvasOf(page, 'a', model));
    expectShaded(image, `cloud ${model}`);
    const samples = expectedPoints(geometry, image.width, image.height);
    expect(samples.length, 'isolated points').toBeGreaterThan(10);
    for (const { x, y, rgb } of samples) {
      const actual = rgbAt(image, x, y);
      expect(
        Math.max(...actual.map((c, i) => Math.abs(c - rgb[i]!))),
        `${model} point at (${x}, ${y}): got ${actual}, the equation gives ${rgb}`,
      ).toBeLessThanOrEqual(3);
    }
  }
});

test('a point cloud by URL shows in points mode; in triangles mode it says to use points mode (once in onError), and shows again back in points mode', async ({
  page,
}) => {
  await openHarness(page);
  const cloud = (mode: string) => [
    { id: 'a', width: 964, props: { mesh: '/meshes/knot-cloud-ascii.ply', mode, antialias: false, controls: false } },
  ];
  await renderInstances(page, cloud('points'));
  await waitReady(page, 'a');
  for (const model of MODELS) expectShaded(await pixelsOf(canvasOf(page, 'a', model)), `cloud ${model}`);
  await expect(page.locator('#a [role="alert"]')).toHaveCount(0);
  await renderInstances(page, cloud('triangles'));
  await expect(page.locator('#a [role="alert"]')).toContainText(
    'it is a point cloud of 1,261 points. Show it with mode="points"',
  );
  await renderInstances(page, cloud('points'));
  await waitReady(page, 'a');
  await expect(page.locator('#a [role="alert"]')).toHaveCount(0);
  expectShaded(await pixelsOf(canvasOf(page, 'a', 'phong')), 'cloud phong again');
  const errors = (await harnessEvents(page)).filter((e) => e.type === 'error');
  expect(errors.map((e) => e.code)).toEqual(['MESH_EMPTY']);
});

// ---- The element: the same files by URL, as a course page gives them --------------------------------------------------

for (const [name, url] of [
  ['Draco GLB', '/fixtures/real/Box_Draco.glb'],
  ['meshopt GLB', '/fixtures/real/pirate.glb'],
  ['PLY with per-face data', '/fixtures/meshes/knot-vcg-binary.ply'],
] as const) {
  test(`the element shows a ${name} (${url}), lit`, async ({ page }) => {
    await page.goto(`${EMBED_URL}/element.html`);
    const root = page.locator('#figure [data-shading-viewports]');
    await expect(root).toHaveAttribute('data-ready', 'true');
    const before = await pixelsOf(page.locator('#figure [data-shading="phong"] canvas'));
    // The element renders the attribute change in one synchronous commit: read data-ready in that same task.
    const readyRightAfter = await page.evaluate((mesh) => {
      document.getElementById('figure')!.setAttribute('mesh', mesh);
      return document.querySelector('#figure [data-shading-viewports]')!.getAttribute('data-ready');
    }, url);
    expect(readyRightAfter).toBe('false');
    await expect(root).toHaveAttribute('data-ready', 'true');
    await expect(page.locator('#figure [role="alert"]')).toHaveCount(0);
    const after = await pixelsOf(page.locator('#figure [data-shading="phong"] canvas'));
    expectShaded(after, name);
    expect(countDifferent(before, after, 2)).toBeGreaterThan(1000);
  });
}

test('under a Content-Security-Policy without wasm-unsafe-eval, a Draco file says what to allow', async ({
  page,
  allowConsoleErrors,
}) => {
  // Chromium reports the refused WebAssembly compile on the console; the sentence in the element is what is tested.
  allowConsoleErrors(/WebAssembly|Content Security Policy|wasm-unsafe-eval|unsafe-eval/i);
  await page.goto(`${EMBED_URL}/csp-element.html`);
  await expect(page.locator('#figure [data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  await page.evaluate(() => document.getElementById('figure')!.setAttribute('mesh', '/fixtures/real/Box_Draco.glb'));
  await expect(page.locator('#figure [role="alert"]')).toContainText(
    "needs WebAssembly, which this page's Content-Security-Policy forbids: add 'wasm-unsafe-eval' to script-src",
  );
});
