// Proves mode="colors" in a real browser: every viewport draws what the reference renderer's colors mode draws on a
// seeded random draw of sizes (odd, non-square, fractional CSS sizes, device pixel ratio 2), rotations, zooms and
// coloured meshes (the built-in triangle, random colours on built-in shapes, and the real PLY, OBJ and glTF fixtures by
// URL), within the testing module's limits (mean ≤ 1 level, ≤ 0.5 % of compared pixels more than 2 levels off); the
// colour triangle's centroid and corners are the values worked out by hand; a mesh without colours says so in the
// viewports; a large course-JSON file keeps its colours through the parsing worker; the element, embed.html and the
// demo's panel take mode="colors"; without WebGL the CPU draws it too. It does not judge
// silhouettes (the mask leaves them out) nor antialiasing (off).
import { existsSync, readFileSync } from 'node:fs';
import { chromium, type Browser, type Page } from '@playwright/test';
import type { BufferGeometry } from 'three';
import { loadMesh } from '../../packages/shading-viewports/src/mesh/loadMesh';
import type { MeshFormat } from '../../packages/shading-viewports/src/mesh/formats/MeshFormat';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference';
import { compareWithReference, readViewportPixels } from '../../packages/shading-viewports/src/testing';
import { expectedColor } from '../oracles/expectedColor';
import { seededRandom } from '../oracles/seededRandom';
import { CHROMIUM_ARGS } from '../../playwright.config';
import { DEMO_URL, EMBED_URL, HARNESS_URL, countDifferent, expect, expectShaded, harnessEvents, test } from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;
// Chosen once, before the first run; not changed after seeing results.
const SEED = 20261222;
const CASES = 7;
const MESHES = [
  'color-triangle',
  'sphere-low',
  'torus',
  '/real/test_pos_color_ascii.ply',
  '/real/cube_with_vertexcolors.obj',
  '/real/BoxVertexColors.gltf',
] as const;
const FORMATS: Record<string, MeshFormat> = { ply: 'ply', obj: 'obj', gltf: 'gltf' };

async function harnessPage(browser: Browser, dpr: number): Promise<Page> {
  const context = await browser.newContext({ deviceScaleFactor: dpr, viewport: { width: 1600, height: 700 } });
  const page = await context.newPage();
  await page.goto(HARNESS_URL);
  await page.waitForFunction(() => typeof window.harness?.render === 'function');
  return page;
}

/** The `mesh` prop of a draw and the geometry the Node side makes of it with the package's own loader. */
async function meshOf(
  name: (typeof MESHES)[number],
  random: () => number,
): Promise<{ prop: unknown; geometry: BufferGeometry }> {
  if (name.startsWith('/real/')) {
    const bytes = readFileSync(`tests/fixtures${name}`);
    const format = FORMATS[name.slice(name.lastIndexOf('.') + 1)]!;
    return {
      prop: name,
      geometry: await loadMesh(
        bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer,
        { format },
      ),
    };
  }
  if (name === 'color-triangle') return { prop: name, geometry: await loadMesh(name) };
  // A built-in shape as course JSON with a random colour at every vertex: the page and Node read the same object.
  const shape = await loadMesh(name);
  const index = shape.getIndex();
  const data = {
    vertexPositions: Array.from(shape.getAttribute('position').array),
    vertexNormals: Array.from(shape.getAttribute('normal').array),
    indices: index ? Array.from(index.array) : undefined,
    vertexColors: Array.from(
      { length: shape.getAttribute('position').count * 3 },
      () => Math.round(random() * 1000) / 1000,
    ),
  };
  return { prop: data, geometry: await loadMesh(data) };
}

test('colors mode: every viewport draws what the reference draws, on a seeded random draw of sizes, rotations, zooms and meshes', async ({
  browser,
}) => {
  test.setTimeout(600_000);
  const random = seededRandom(SEED);
  const between = (a: number, b: number) => a + (b - a) * random();
  const pages = new Map<number, Page>();
  const rows: string[] = [];
  for (let index = 0; index < CASES; index++) {
    // A uniformly random rotation (Shoemake's method), except for the triangle, which faces the camera or turns a little.
    const [a, b, c] = [random(), random(), random()];
    const rotation: [number, number, number, number] = [
      Math.sqrt(1 - a) * Math.sin(2 * Math.PI * b),
      Math.sqrt(1 - a) * Math.cos(2 * Math.PI * b),
      Math.sqrt(a) * Math.sin(2 * Math.PI * c),
      Math.sqrt(a) * Math.cos(2 * Math.PI * c),
    ];
    const name = MESHES[index % MESHES.length]!;
    const turn = between(-0.5, 0.5);
    const props = {
      mode: 'colors',
      rotation: name === 'color-triangle' ? [Math.sin(turn / 2), 0, 0, Math.cos(turn / 2)] : rotation,
      zoom: Math.round(between(0.8, 1.4) * 100) / 100,
    };
    const dpr = index % 3 === 2 ? 2 : 1;
    // Odd pixel counts, not square, at least 160 CSS px wide (side by side), a quarter pixel that the floor takes away.
    const pixels = {
      width: Math.max(2 * Math.floor(between(80, 200)) + 1, 160 * dpr + 1),
      height: 2 * Math.floor(between(70, 190)) + 1,
    };
    const css = { width: pixels.width / dpr + 0.25 / dpr, height: pixels.height / dpr + 0.25 / dpr };
    const mesh = await meshOf(name, random);
    if (!pages.has(dpr)) pages.set(dpr, await harnessPage(browser, dpr));
    const page = pages.get(dpr)!;
    await page.evaluate(
      ({ css, props, mesh }) =>
        window.harness.render([
          {
            id: 'a',
            width: 3 * css.width + 4,
            height: css.height,
            props: { mesh, antialias: false, controls: false, ...props },
          },
        ]),
      { css, props, mesh: mesh.prop },
    );
    await expect(page.locator('#a [data-shading-viewports]')).toHaveAttribute('data-ready', 'true', {
      timeout: 60_000,
    });
    for (const model of MODELS) {
      const gpu = await readViewportPixels(page, model, '#a');
      expect([gpu.width, gpu.height], `case ${index}: the canvas's pixels`).toEqual([pixels.width, pixels.height]);
      const frame = renderReferenceFrame({
        geometry: mesh.geometry,
        model,
        mode: 'colors',
        width: gpu.width,
        height: gpu.height,
        rotation: props.rotation as [number, number, number, number],
        zoom: props.zoom,
      });
      const result = compareWithReference(gpu, frame, { minComparedFraction: 0 });
      rows.push(
        `${index} ${name.padEnd(32)} ${`${pixels.width}x${pixels.height}@${dpr}`.padEnd(12)} ${model.padEnd(8)} mean ${result.meanError.toFixed(3)} off ${(100 * result.offFraction).toFixed(2)} % worst ${result.worstError} of ${result.compared}`,
      );
      expect.soft(result.compared, `case ${index} ${model}: pixels compared`).toBeGreaterThan(1000);
      expect
        .soft(
          result.passed,
          `case ${index} (${name}, ${pixels.width}x${pixels.height} at ${dpr}) ${model}: ${result.failures.join('; ')}`,
        )
        .toBe(true);
    }
  }
  console.log([`seed ${SEED}:`, ...rows].join('\n'));
  for (const page of pages.values()) await page.context().close();
});

test("the colour triangle's centroid is a third of each colour, its corners their colours, as worked out by hand and by a ray caster", async ({
  browser,
}) => {
  const page = await harnessPage(browser, 1);
  // As in tests/unit/reference/colorsMode.test.ts: the centroid is at NDC (0, −0.175608), so in an S × S canvas at
  // column S / 2 and row (1 + 0.175608) / 2 · S; for S = 161 that is row 94.64, and the centre of pixel (80, 94) is
  // 0.14 pixel above it. The triangle is 1.5 / 1.145644 / 1.242641 · S / 2 = 84.8 pixels high, so that moves red by
  // 0.14 / 84.8 · 255 = 0.4 of a level: (85, 85, 85) within a level or two.
  const S = 161;
  await page.evaluate(
    (S) =>
      window.harness.render([
        {
          id: 'a',
          width: 3 * S + 4,
          height: S,
          props: { mesh: 'color-triangle', mode: 'colors', antialias: false, controls: false },
        },
      ]),
    S,
  );
  const geometry = await loadMesh('color-triangle');
  // The ray-cast blend at every pixel whose centre, and the centres two pixels around it, lie inside the triangle.
  const oracle = Array.from({ length: S * S }, (_, i) => expectedColor(geometry, S, S, i % S, Math.floor(i / S)));
  const inside = (x: number, y: number) =>
    [-2, 0, 2].every((dy) => [-2, 0, 2].every((dx) => oracle[(y + dy) * S + x + dx] !== null));
  const row = ((1 + 0.175608) / 2) * S;
  expect(Math.abs(Math.floor(row) + 0.5 - row)).toBeLessThan(0.15);
  const half = (0.866025 / 1.145644 / 1.242641) * (S / 2);
  const [top, bottom] = [((1 - 0.75 / 1.145644 / 1.242641) / 2) * S, ((1 + 0.75 / 1.145644 / 1.242641) / 2) * S];
  for (const model of MODELS) {
    const picture = await readViewportPixels(page, model, '#a');
    expect([picture.width, picture.height]).toEqual([S, S]);
    const at = (x: number, y: number) => [0, 1, 2].map((k) => picture.data[4 * (y * S + x) + k]!);
    const centroid = at(Math.floor(S / 2), Math.floor(row));
    for (const channel of centroid)
      expect(Math.abs(channel - 85), `${model} centroid ${centroid}`).toBeLessThanOrEqual(2);
    // Near each corner (three pixels inside): mostly that corner's colour.
    for (const { x, y, colour } of [
      { x: Math.floor(S / 2), y: Math.ceil(top) + 3, colour: [255, 0, 0] },
      { x: Math.floor(S / 2 - half) + 3, y: Math.floor(bottom) - 2, colour: [0, 255, 0] },
      { x: Math.floor(S / 2 + half) - 3, y: Math.floor(bottom) - 2, colour: [0, 0, 255] },
    ]) {
      at(x, y).forEach((channel, k) =>
        expect(Math.abs(channel - colour[k]!), `${model} (${x}, ${y}) ${at(x, y)} near ${colour}`).toBeLessThanOrEqual(
          30,
        ),
      );
    }
    let compared = 0;
    let worst = 0;
    for (let y = 2; y < S - 2; y++) {
      for (let x = 2; x < S - 2; x++) {
        if (!inside(x, y)) continue;
        const expected = oracle[y * S + x]!;
        at(x, y).forEach((channel, k) => (worst = Math.max(worst, Math.abs(channel - expected[k]!))));
        compared++;
      }
    }
    expect(compared, 'pixels inside the triangle').toBeGreaterThan(2000);
    expect(worst, `${model}: largest difference from the ray-cast blend`).toBeLessThanOrEqual(2);
  }
  await page.context().close();
});

test('a mesh without colours in colors mode says so in the viewports and to onError; another mode draws it again', async ({
  page,
}) => {
  await page.goto(HARNESS_URL);
  await page.waitForFunction(() => typeof window.harness?.render === 'function');
  const render = (mode: string) =>
    page.evaluate(
      (mode) =>
        window.harness.render([
          { id: 'a', width: 964, height: 300, props: { mesh: 'sphere-low', mode, antialias: false, controls: false } },
        ]),
      mode,
    );
  await render('colors');
  const alert = page.locator('#a [role="alert"]');
  await expect(alert).toContainText(
    'The mesh has no vertex colours, which mode="colors" draws: add them (docs/meshes.md)',
  );
  await expect(alert).toContainText('or choose another mode');
  // The message lies over the viewports, where the picture would be.
  const [box, viewports] = await Promise.all([
    alert.boundingBox(),
    page.locator('#a [data-shading="phong"]').boundingBox(),
  ]);
  expect(
    box && viewports && box.y < viewports.y + viewports.height && box.y + box.height > viewports.y,
    'the message overlaps the viewports',
  ).toBe(true);
  await render('triangles');
  await expect(alert).toHaveCount(0);
  await expect(page.locator('#a [data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const errors = (await harnessEvents(page)).filter((e) => e.type === 'error');
  expect(errors.map((e) => e.code)).toEqual(['MESH_NO_COLORS']);
});

test('embed.html and the element take mode=colors from the URL and the attribute', async ({ page }) => {
  await page.goto(`${EMBED_URL}/dist/embed.html?mesh=color-triangle&mode=colors&models=phong`);
  const root = page.locator('[data-shading-viewports]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  const figure = await page.evaluate(() => document.querySelector('shading-viewports')?.getAttribute('mode'));
  expect(figure).toBe('colors');
  const picture = await readViewportPixels(page, 'phong', 'shading-viewports');
  // The middle column, from the top: the colours go from red (near the top corner) towards green and blue.
  const column = Math.floor(picture.width / 2);
  const rows = Array.from({ length: picture.height }, (_, y) => 4 * (y * picture.width + column)).filter(
    (i) => picture.data[i]! + picture.data[i + 1]! + picture.data[i + 2]! > 200,
  );
  expect(rows.length, 'rows of the triangle in the middle column').toBeGreaterThan(20);
  const [top, bottom] = [rows[0]!, rows[rows.length - 1]!];
  expect(picture.data[top]!, 'red near the top corner').toBeGreaterThan(200);
  expect(picture.data[bottom]!, 'little red at the bottom edge').toBeLessThan(40);
  expect(
    Math.abs(picture.data[bottom + 1]! - picture.data[bottom + 2]!),
    'green and blue alike at the bottom edge',
  ).toBeLessThan(20);
});

test('without WebGL, colors mode is drawn on the CPU by the reference, and a mesh without colours says so', async () => {
  const executablePath =
    process.env.CHROMIUM_PATH ?? (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);
  const cpu = await chromium.launch({
    ...(executablePath && { executablePath }),
    args: [...CHROMIUM_ARGS, '--disable-3d-apis'],
  });
  try {
    const page = await cpu.newPage({ viewport: { width: 1300, height: 700 } });
    await page.goto(HARNESS_URL);
    await page.waitForFunction(() => typeof window.harness?.render === 'function');
    const props = { mode: 'colors', rotation: [0.3, 0.2, 0, 0.933], antialias: false, controls: false };
    const data = {
      vertexPositions: [-1, -1, 0, 1, -1, 0.5, 0, 1, -0.5],
      vertexColors: [0.9, 0.1, 0.3, 0.2, 0.8, 0.4, 0.1, 0.3, 1],
    };
    await page.evaluate(
      ({ props, data }) =>
        window.harness.render([{ id: 'a', width: 3 * 241 + 4, height: 201, props: { ...props, mesh: data } }]),
      { props, data },
    );
    await expect(page.locator('#a [data-shading-viewports]')).toHaveAttribute('data-renderer', 'cpu');
    const geometry = await loadMesh(data);
    for (const model of MODELS) {
      const picture = await readViewportPixels(page, model, '#a');
      const frame = renderReferenceFrame({
        geometry,
        model,
        mode: 'colors',
        width: picture.width,
        height: picture.height,
        rotation: props.rotation as [number, number, number, number],
      });
      const result = compareWithReference(picture, frame, { minComparedFraction: 0 });
      expect(result.compared, `${model}: pixels compared`).toBeGreaterThan(3000);
      expect(result.worstError, `${model}: the CPU picture is the reference's`).toBe(0);
    }
    await page.evaluate(() =>
      window.harness.render([
        { id: 'a', width: 964, height: 201, props: { mesh: 'sphere-low', mode: 'colors', controls: false } },
      ]),
    );
    await expect(page.locator('#a [role="alert"]')).toContainText(
      'The mesh has no vertex colours, which mode="colors" draws: add them (docs/meshes.md)',
    );
  } finally {
    await cpu.close();
  }
});

test("the demo's colour triangle, drawn as colors from the panel: the same picture in every viewport", async ({
  page,
}) => {
  await page.goto(`${DEMO_URL}/?mesh=color-triangle`);
  const root = page.locator('[data-shading-viewports]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  await page.getByLabel('draw as', { exact: true }).selectOption('colors');
  await expect(root).toHaveAttribute('data-ready', 'true');
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  // The canvases' own pixels (a screenshot would hold each viewport's label).
  const read = async (m: (typeof MODELS)[number]) => {
    const picture = await readViewportPixels(page, m);
    return { width: picture.width, height: picture.height, data: Buffer.from(picture.data) };
  };
  const [flat, gouraud, phong] = [await read('flat'), await read('gouraud'), await read('phong')];
  expect([flat.width, gouraud.width]).toEqual([phong.width, phong.width]);
  expectShaded(phong!, 'the colour triangle');
  expect(countDifferent(flat!, phong!, 0), 'flat and phong show the same picture').toBe(0);
  expect(countDifferent(gouraud!, phong!, 0), 'gouraud and phong show the same picture').toBe(0);
  // Pure corners: a red, a green and a blue pixel somewhere (no lit material gives all three).
  const has = (test: (r: number, g: number, b: number) => boolean) => {
    for (let i = 0; i < phong!.data.length; i += 4)
      if (test(phong!.data[i]!, phong!.data[i + 1]!, phong!.data[i + 2]!)) return true;
    return false;
  };
  expect(
    has((r, g, b) => r > 230 && g < 25 && b < 25),
    'a red corner',
  ).toBe(true);
  expect(
    has((r, g, b) => g > 230 && r < 25 && b < 25),
    'a green corner',
  ).toBe(true);
  expect(
    has((r, g, b) => b > 230 && r < 25 && g < 25),
    'a blue corner',
  ).toBe(true);
});

test('a course-JSON file of 1 MB or more keeps its colours through the parsing worker', async ({ page }) => {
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
  await page.goto(HARNESS_URL);
  await page.waitForFunction(() => typeof window.harness?.render === 'function');
  // A strip of 20 000 triangles whose vertex i (of 2 per column) has the colour ((column % 256) / 255, row, 0.5).
  const result = await page.evaluate(async () => {
    const positions: number[] = [];
    const colors: number[] = [];
    for (let i = 0; i < 10_001; i++) {
      for (const y of [0, 1]) {
        positions.push(i / 100, y, 0);
        colors.push((i % 256) / 255, y, 0.5);
      }
    }
    const indices: number[] = [];
    for (let i = 0; i < 10_000; i++) indices.push(2 * i, 2 * i + 2, 2 * i + 1, 2 * i + 1, 2 * i + 2, 2 * i + 3);
    const text = JSON.stringify({ vertexPositions: positions, vertexColors: colors, indices });
    const geometry = await window.harness.loadMesh(new Blob([text]), { format: 'course-json' });
    const p = geometry.getAttribute('position');
    const c = geometry.getAttribute('color');
    let wrong = 0;
    for (let v = 0; v < p.count; v++) {
      const column = Math.round(p.getX(v) * 100);
      if (
        Math.abs(c.getX(v) - (column % 256) / 255) > 1e-6 ||
        c.getY(v) !== p.getY(v) ||
        Math.abs(c.getZ(v) - 0.5) > 1e-6
      )
        wrong++;
    }
    return {
      bytes: text.length,
      vertices: p.count,
      colours: c.count,
      wrong,
      workers: (window as unknown as { workersStarted: number }).workersStarted,
    };
  });
  expect(result.bytes).toBeGreaterThan(1_000_000);
  expect(result.workers, 'the file was parsed in a worker').toBeGreaterThanOrEqual(1);
  expect(result.colours).toBe(result.vertices);
  expect(result.wrong, 'vertices whose colour is not the one written for their position').toBe(0);
});
