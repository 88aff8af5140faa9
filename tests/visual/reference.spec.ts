// Proves the GPU draws what the software reference renderer (shading-viewports/reference) draws: whole canvases of
// sphere, cube, teapot and scaled teapot, every model, two lights, compared pixel for pixel away from silhouettes
// (and, for flat shading, triangle edges), and that the naive normal matrix visibly changes the scaled teapot. It
// does not judge silhouette or edge pixels, nor antialiasing (all canvases here are drawn with antialias off).
import { writeFileSync } from 'node:fs';
import { parseColor } from '../../packages/shading-viewports/src/core/parseColor';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference';
import {
  compareWithReference,
  referenceMask,
  type ReferenceComparison,
} from '../../packages/shading-viewports/src/testing';
import type { NormalMatrixMode } from '../../packages/shading-viewports/src/props/resolveProps';
import {
  diffPng,
  LIGHTS,
  MODELS,
  rotationAfterKeys,
  SCENES,
  sceneGeometry,
  type ReferenceLight,
  type ReferenceScene,
} from './referenceScenes';
import {
  canvasOf,
  countDifferent,
  expect,
  expectShaded,
  openHarness,
  pixelsOf,
  renderInstances,
  test,
  waitReady,
  type Pixels,
} from './support';
import type { Page, TestInfo } from '@playwright/test';

// Three 320 px canvases and two 2 px gaps: whole pixels, so each screenshot pixel is one canvas pixel.
const WIDTH = 964;
// Limits of the comparison, per scene and model.
const MAX_MEAN_ERROR = 1;
const MAX_FRACTION_OFF = 0.005;

const rows: string[] = [];
const row = (scene: string, model: string, c: ReferenceComparison) =>
  `${scene.padEnd(40)} ${model.padEnd(8)} ${c.meanError.toFixed(3).padStart(6)} ${(100 * c.offFraction).toFixed(3).padStart(7)} % ${String(c.worstError).padStart(4)} ${String(c.compared).padStart(7)}`;
const HEADER = `${'scene'.padEnd(40)} ${'model'.padEnd(8)} ${'mean'.padStart(6)} ${'off'.padStart(9)} ${'max'.padStart(4)} ${'pixels'.padStart(7)}`;

/** Renders `scene` under `light` in the harness and returns each model's screenshot. */
async function gpuPictures(
  page: Page,
  scene: ReferenceScene,
  light: ReferenceLight,
  normalMatrix: NormalMatrixMode,
  id = 'a',
): Promise<Record<string, Pixels>> {
  await renderInstances(page, [
    {
      id,
      geometry: scene.geometry,
      width: WIDTH,
      props: {
        antialias: false,
        controls: false,
        light: { position: light.position, color: light.color },
        material: light.material,
        normalMatrix,
        ...(scene.scale ? { scale: scene.scale } : {}),
      },
    },
  ]);
  await waitReady(page, id);
  if (scene.keys) {
    // The viewports are not linked: turn each one by the same key presses.
    for (const model of MODELS) {
      await canvasOf(page, id, model).focus();
      for (const key of scene.keys) await page.keyboard.press(key);
    }
    await waitReady(page, id);
  }
  const pictures: Record<string, Pixels> = {};
  for (const model of MODELS) {
    const image = await pixelsOf(canvasOf(page, id, model));
    expectShaded(image, `${scene.name} ${model}`);
    pictures[model] = image;
  }
  return pictures;
}

/** The reference frame of one model of a scene, at the size of the screenshot. */
function referenceFor(
  scene: ReferenceScene,
  light: ReferenceLight,
  model: (typeof MODELS)[number],
  image: Pixels,
  normalMatrix: NormalMatrixMode,
) {
  return renderReferenceFrame({
    geometry: sceneGeometry(scene.geometry),
    model,
    light: { position: light.position, color: parseColor(light.color)! },
    material: light.material,
    rotation: rotationAfterKeys(scene.keys),
    scale: scene.scale ?? [1, 1, 1],
    normalMatrix,
    width: image.width,
    height: image.height,
  });
}

/** Compares every model of a scene with the reference; logs the figures and writes a diff PNG for any failure. */
function expectMatchesReference(
  testInfo: TestInfo,
  label: string,
  scene: ReferenceScene,
  light: ReferenceLight,
  pictures: Record<string, Pixels>,
  normalMatrix: NormalMatrixMode,
) {
  for (const model of MODELS) {
    const image = pictures[model]!;
    const frame = referenceFor(scene, light, model, image, normalMatrix);
    const sameTriangle = model === 'flat';
    const result = compareWithReference(image, frame, {
      sameTriangle,
      maxMeanError: MAX_MEAN_ERROR,
      maxOffFraction: MAX_FRACTION_OFF,
    });
    rows.push(row(label, model, result));
    console.log(row(label, model, result));
    if (!result.passed) {
      const file = testInfo.outputPath(`${label.replace(/[^a-z0-9]+/gi, '-')}-${model}-diff.png`);
      writeFileSync(file, diffPng(image, frame.pixels, referenceMask(frame, { sameTriangle })));
      console.log(`  diff (GPU | reference | error): ${file}`);
    }
    // A mask that kept almost nothing would let any picture pass.
    expect
      .soft(result.compared, `${label} ${model}: pixels compared`)
      .toBeGreaterThan(image.width * image.height * 0.04);
    expect
      .soft(result.meanError, `${label} ${model}: mean absolute error (levels)`)
      .toBeLessThanOrEqual(MAX_MEAN_ERROR);
    expect
      .soft(result.offFraction, `${label} ${model}: fraction of pixels more than 2 levels off`)
      .toBeLessThanOrEqual(MAX_FRACTION_OFF);
  }
}

test.afterAll(() => {
  if (rows.length > 0)
    console.log(['GPU against reference (mean and max error in 8-bit levels):', HEADER, ...rows].join('\n'));
});

for (const scene of SCENES) {
  for (const light of LIGHTS) {
    const label = `${scene.name}, ${light.name}, ${light.material}`;
    test(`GPU matches the reference renderer: ${label}`, async ({ page }, testInfo) => {
      await openHarness(page);
      const pictures = await gpuPictures(page, scene, light, 'inverse-transpose');
      expectMatchesReference(testInfo, label, scene, light, pictures, 'inverse-transpose');
    });
  }
}

test('the naive normal matrix visibly changes the scaled teapot, and the GPU and the reference agree on it', async ({
  page,
}, testInfo) => {
  const scene = SCENES.find((s) => s.scale)!;
  const light = LIGHTS[0]!;
  await openHarness(page);
  const right = await gpuPictures(page, scene, light, 'inverse-transpose', 'right');
  const naive = await gpuPictures(page, scene, light, 'model-view', 'naive');
  expectMatchesReference(testInfo, `${scene.name}, naive normal matrix`, scene, light, naive, 'model-view');
  for (const model of MODELS) {
    const total = right[model]!.width * right[model]!.height;
    const changed = countDifferent(right[model]!, naive[model]!, 2);
    console.log(
      `naive against right normal matrix, ${model}: ${changed} pixels (${((100 * changed) / total).toFixed(1)} %) more than 2 levels apart`,
    );
    // Flat shading takes its normal from the triangle's plane, so the normal matrix cannot matter there.
    if (model === 'flat') expect.soft(changed, 'flat').toBe(0);
    else expect.soft(changed, model).toBeGreaterThan(total * 0.03);
  }
});
