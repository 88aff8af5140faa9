// Proves the GPU and the reference renderer agree on scenes nobody chose: a seeded random draw of canvas sizes
// (150–500 × 150–500 pixels, fractional CSS sizes, device pixel ratio 1 and 2), lights (position and colour),
// materials (presets and CSS colours), rotations, zooms and meshes (with and without normals), every model, each
// within the testing module's limits (mean ≤ 1 level, ≤ 0.5 % of compared pixels more than 2 levels off); and that
// what a canvas shows on screen is the very picture readViewportPixels reads. It does not judge silhouettes (the mask
// leaves them out) nor antialiasing (off).
import { readFileSync, writeFileSync } from 'node:fs';
import type { BufferGeometry } from 'three';
import type { Browser, Page } from '@playwright/test';
import { MATERIAL_PRESET_NAMES } from '../../packages/shading-viewports/src/core/materialPresets';
import { loadMesh } from '../../packages/shading-viewports/src/mesh/loadMesh';
import { parseCourseMesh } from '../../packages/shading-viewports/src/mesh/formats/courseJson/parseCourseMesh';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference';
import {
  compareWithReference,
  decodePng,
  readViewportPixels,
  referenceMask,
} from '../../packages/shading-viewports/src/testing';
import { seededRandom } from '../oracles/seededRandom';
import { TEST_GEOMETRIES } from './harness/src/testGeometries';
import { diffPng } from './referenceScenes';
import { HARNESS_URL, expect, test } from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;
// Chosen once, before the first run; not changed after seeing results.
const SEED = 20261216;
const CASES = 14;
const MESHES = ['teapot', 'sphere-low', 'torus', 'cylinder', 'cube', 'bare-sphere'] as const;

interface Case {
  index: number;
  mesh: (typeof MESHES)[number];
  /** Canvas pixels, and the device pixel ratio; the CSS size is pixels / ratio plus a fraction that floors away. */
  pixels: { width: number; height: number };
  dpr: 1 | 2;
  props: {
    light: { position: [number, number, number]; color: string };
    material: unknown;
    rotation: [number, number, number, number];
    zoom: number;
  };
}

function hex(random: () => number): string {
  return `#${[0, 1, 2]
    .map(() =>
      Math.floor(random() * 256)
        .toString(16)
        .padStart(2, '0'),
    )
    .join('')}`;
}

function drawCases(): Case[] {
  const random = seededRandom(SEED);
  const between = (a: number, b: number) => a + (b - a) * random();
  return Array.from({ length: CASES }, (_, index) => {
    // A light 2.5 to 8 units from the centre, in any direction, of a bright colour.
    const [u, v] = [between(-1, 1), between(0, 2 * Math.PI)];
    const r = between(2.5, 8);
    const s = Math.sqrt(1 - u * u);
    const light = {
      position: [r * s * Math.cos(v), r * s * Math.sin(v), r * u] as [number, number, number],
      color: `rgb(${[0, 1, 2].map(() => Math.round(between(140, 255))).join(', ')})`,
    };
    const material =
      random() < 0.5
        ? MATERIAL_PRESET_NAMES[Math.floor(random() * MATERIAL_PRESET_NAMES.length)]
        : {
            ambient: `rgb(${[0, 1, 2].map(() => Math.round(between(0, 60))).join(', ')})`,
            diffuse: hex(random),
            specular: hex(random),
            shininess: Math.round(between(2, 128)),
          };
    // A uniformly random rotation (Shoemake's method).
    const [a, b, c] = [random(), random(), random()];
    const rotation: [number, number, number, number] = [
      Math.sqrt(1 - a) * Math.sin(2 * Math.PI * b),
      Math.sqrt(1 - a) * Math.cos(2 * Math.PI * b),
      Math.sqrt(a) * Math.sin(2 * Math.PI * c),
      Math.sqrt(a) * Math.cos(2 * Math.PI * c),
    ];
    const drawn: Case = {
      index,
      mesh: MESHES[Math.floor(random() * MESHES.length)]!,
      pixels: { width: Math.round(between(150, 500)), height: Math.round(between(150, 500)) },
      dpr: random() < 0.35 ? 2 : 1,
      props: { light, material, rotation, zoom: Math.round(between(0.7, 1.5) * 100) / 100 },
    };
    // Below 160 CSS px a viewport is narrower than the component lays out side by side (it rearranges into rows):
    // such widths are drawn at the smallest side-by-side width instead (the draws themselves stay as seeded).
    drawn.pixels.width = Math.max(drawn.pixels.width, 160 * drawn.dpr);
    return drawn;
  });
}

const geometries = new Map<string, Promise<BufferGeometry>>();
/**
 * The mesh on the Node side, as the page gets it: a built-in name through the package's loader (the teapot, a JSON
 * module there, from its file through the same course-JSON reader), or the harness's geometry.
 */
function geometryOf(mesh: Case['mesh']): Promise<BufferGeometry> {
  const teapot = () =>
    parseCourseMesh(JSON.parse(readFileSync('packages/shading-viewports/src/mesh/primitives/teapot.json', 'utf8')));
  if (!geometries.has(mesh))
    geometries.set(
      mesh,
      mesh === 'bare-sphere'
        ? Promise.resolve(TEST_GEOMETRIES['bare-sphere']())
        : mesh === 'teapot'
          ? Promise.resolve(teapot())
          : loadMesh(mesh),
    );
  return geometries.get(mesh)!;
}

async function pageWithRatio(browser: Browser, dpr: number): Promise<Page> {
  const context = await browser.newContext({ deviceScaleFactor: dpr, viewport: { width: 1600, height: 700 } });
  const page = await context.newPage();
  await page.goto(HARNESS_URL);
  await page.waitForFunction(() => typeof window.harness?.render === 'function');
  return page;
}

/** Renders one case (three viewports whose canvases get `pixels`) and returns each model's canvas pixels. */
async function gpuPictures(page: Page, c: Case) {
  // CSS size: the pixels over the ratio, plus a quarter pixel that the floor of the canvas size takes away again.
  const css = { width: c.pixels.width / c.dpr + 0.25 / c.dpr, height: c.pixels.height / c.dpr + 0.25 / c.dpr };
  await page.evaluate(
    ({ c, css }) =>
      window.harness.render([
        {
          id: 'a',
          ...(c.mesh === 'bare-sphere' ? { geometry: 'bare-sphere' as const } : {}),
          width: 3 * css.width + 4,
          height: css.height,
          props: {
            ...(c.mesh === 'bare-sphere' ? {} : { mesh: c.mesh }),
            antialias: false,
            controls: false,
            ...c.props,
          },
        },
      ]),
    { c, css },
  );
  await expect(page.locator('#a [data-shading-viewports]')).toHaveAttribute('data-ready', 'true', { timeout: 60_000 });
  const pictures: Record<string, Awaited<ReturnType<typeof readViewportPixels>>> = {};
  for (const model of MODELS) pictures[model] = await readViewportPixels(page, model, '#a');
  return pictures;
}

test('GPU and reference agree on a seeded random draw of sizes, lights, materials, rotations and meshes', async ({
  browser,
}, testInfo) => {
  test.setTimeout(900_000);
  const cases = drawCases();
  const pages = new Map<number, Page>();
  const rows: string[] = [];
  let compared = 0;
  let off = 0;
  let meanSum = 0;
  for (const c of cases) {
    if (!pages.has(c.dpr)) pages.set(c.dpr, await pageWithRatio(browser, c.dpr));
    const pictures = await gpuPictures(pages.get(c.dpr)!, c);
    const geometry = await geometryOf(c.mesh);
    for (const model of MODELS) {
      const pixels = pictures[model]!;
      expect([pixels.width, pixels.height], `case ${c.index}: the canvas's pixels`).toEqual([
        c.pixels.width,
        c.pixels.height,
      ]);
      const frame = renderReferenceFrame({
        geometry,
        model,
        width: pixels.width,
        height: pixels.height,
        ...(c.props as object),
      } as Parameters<typeof renderReferenceFrame>[0]);
      // Every case counts, however little of it the mask keeps (a teapot 180 pixels high in flat shading keeps few):
      // the claim is about the pixels compared, so the minimum share is asked of the whole draw instead, below.
      const result = compareWithReference(pixels, frame, { sameTriangle: model === 'flat', minComparedFraction: 0 });
      expect.soft(result.compared, `case ${c.index} ${model}: pixels compared`).toBeGreaterThan(300);
      compared += result.compared;
      off += result.offFraction * result.compared;
      meanSum += result.meanError * result.compared;
      const material = typeof c.props.material === 'string' ? c.props.material : 'css colours';
      rows.push(
        `${String(c.index).padStart(2)} ${c.mesh.padEnd(11)} ${`${c.pixels.width}x${c.pixels.height}@${c.dpr}`.padEnd(12)} ${material.padEnd(13)} ${model.padEnd(8)} ${result.meanError.toFixed(3).padStart(6)} ${(100 * result.offFraction).toFixed(2).padStart(6)} % ${String(result.compared).padStart(7)}`,
      );
      if (!result.passed) {
        const file = testInfo.outputPath(`case-${c.index}-${model}.png`);
        writeFileSync(file, diffPng(pixels, frame.pixels, referenceMask(frame, { sameTriangle: model === 'flat' })));
        console.log(`  case ${c.index} ${model}: GPU | reference | difference in ${file}`);
      }
      expect
        .soft(
          result.passed,
          `case ${c.index} (${c.mesh}, ${c.pixels.width}x${c.pixels.height} at ratio ${c.dpr}) ${model}: ${result.failures.join('; ')}`,
        )
        .toBe(true);
    }
  }
  console.log(
    [
      `seed ${SEED}, ${CASES} cases: case mesh size@dpr material model mean off compared`,
      ...rows,
      `all: mean ${(meanSum / compared).toFixed(3)} levels, ${((100 * off) / compared).toFixed(3)} % of ${compared} pixels more than 2 levels off`,
    ].join('\n'),
  );
  expect(compared, 'pixels compared over the whole draw').toBeGreaterThan(1_000_000);
  expect(meanSum / compared).toBeLessThanOrEqual(1);
  expect(off / compared).toBeLessThanOrEqual(0.005);
  for (const page of pages.values()) await page.context().close();
});

test('the canvas shows on screen exactly what readViewportPixels reads, at a fractional size and at ratio 2', async ({
  browser,
}) => {
  for (const dpr of [1, 2] as const) {
    const page = await pageWithRatio(browser, dpr);
    const css = { width: 241.6, height: 187.3 };
    const props = {
      mesh: 'teapot',
      antialias: false,
      controls: false,
      models: ['phong'],
      rotation: [0.1, 0.4, 0, 0.9],
    };
    await page.evaluate(
      ({ css, props }) => window.harness.render([{ id: 'a', width: css.width, height: css.height, props }]),
      { css, props },
    );
    await expect(page.locator('#a [data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
    // The drawing buffer itself, read in the frame that drew it, before any read-back has drawn the viewport again:
    // a prop change makes the canvas ask for a frame; a later animation-frame callback runs right after that draw.
    const onScreen = await page.evaluate(
      ({ css, props }) =>
        new Promise<string>((resolve) => {
          window.harness.render([
            { id: 'a', width: css.width, height: css.height, props: { ...props, background: '#262627' } },
          ]);
          requestAnimationFrame(() =>
            resolve((document.querySelector('#a canvas') as HTMLCanvasElement).toDataURL('image/png')),
          );
        }),
      { css, props },
    );
    await expect(page.locator('#a [data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
    const read = await readViewportPixels(page, 'phong', '#a');
    const shown = await decodePng(Buffer.from(onScreen.split(',')[1]!, 'base64'));
    expect([shown.width, shown.height]).toEqual([read.width, read.height]);
    expect([read.width, read.height]).toEqual([Math.floor(css.width * dpr), Math.floor(css.height * dpr)]);
    let differing = 0;
    for (let i = 0; i < read.data.length; i += 4) {
      const same = [0, 1, 2].every((k) => Math.abs(read.data[i + k]! - shown.data[i + k]!) <= 1);
      if (!same) differing++;
    }
    expect(differing, `ratio ${dpr}: pixels that differ between the screen and the read-back`).toBe(0);
    await page.context().close();
  }
});
