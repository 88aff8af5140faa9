// Proves students' programs run as written through the `shaders` prop: complete GLSL ES 3.00 and 1.00 programs in
// their own names, fed by their bindings, draw what the reference renderer draws (every model, at an odd, non-square,
// fractional size, on a mesh without normals), the flipped specular sign does not; the panel moves bound uniforms;
// an ES 1.00 flat shader's dFdx fails with the driver's log on the user's own lines; an unbound or mistyped uniform is
// a SHADER_BINDING error in its own viewport while the others draw; the code that prepares programs is fetched only for
// the `shaders` prop, and data-ready waits for it. It grades no class (tests/cli does).
import { readFileSync } from 'node:fs';
import { renderReferenceFrame } from 'shading-viewports/reference';
import { compareWithReference, readViewportPixels } from 'shading-viewports/testing';
import { TEST_GEOMETRIES } from './harness/src/testGeometries';
import { SUBMISSIONS_DIR, submissionShaders } from './submissionFixtures';
import {
  canvasOf,
  distinctColours,
  expect,
  expectShaded,
  harnessEvents,
  instanceRoot,
  openHarness,
  pixelsOf,
  renderInstances,
  test,
  waitReady,
} from './support';
import type { Page } from '@playwright/test';

const MODELS = ['flat', 'gouraud', 'phong'] as const;
// Viewports of 263.5 x 211.25 CSS pixels (three of them, 2 px apart): fractional, odd once floored, not square.
const CELL = { width: 263.5, height: 211.25 };
const INSTANCE_WIDTH = 3 * CELL.width + 4;
const LIGHT = { position: [-3, 2, 4] as [number, number, number], color: '#ffe0c0' };

async function show(page: Page, shaders: Record<string, unknown>, props: Record<string, unknown> = {}) {
  await renderInstances(page, [
    {
      id: 'a',
      geometry: 'bare-sphere',
      width: INSTANCE_WIDTH,
      height: CELL.height,
      props: { antialias: false, controls: false, light: LIGHT, material: 'jade', shaders, ...props },
    },
  ]);
  await waitReady(page, 'a');
}

/** Each model's viewport against the reference of the same scene, at the canvas's own resolution. */
async function compareAll(page: Page, label: string, scene: { light?: unknown; material?: unknown } = {}) {
  const results: Record<string, ReturnType<typeof compareWithReference>> = {};
  for (const model of MODELS) {
    const pixels = await readViewportPixels(page, model, '#a');
    expect([pixels.width, pixels.height], 'the canvas has floor(CSS size) pixels').toEqual([
      Math.floor(CELL.width),
      Math.floor(CELL.height),
    ]);
    const frame = renderReferenceFrame({
      geometry: TEST_GEOMETRIES['bare-sphere'](),
      model,
      width: pixels.width,
      height: pixels.height,
      light: LIGHT,
      material: 'jade',
      ...scene,
    } as Parameters<typeof renderReferenceFrame>[0]);
    results[model] = compareWithReference(pixels, frame, { sameTriangle: model === 'flat' });
    const r = results[model]!;
    console.log(
      `${label.padEnd(34)} ${model.padEnd(8)} mean ${r.meanError.toFixed(3)}  off ${(100 * r.offFraction).toFixed(2)} %  of ${r.compared}`,
    );
  }
  return results;
}

test.describe('complete student programs', () => {
  for (const name of ['own-es300', 'own-es100']) {
    test(`${name}: draws what the reference draws in every model, at a fractional non-square size, on a mesh without normals`, async ({
      page,
    }) => {
      await openHarness(page);
      await show(page, submissionShaders(name));
      for (const model of MODELS) expectShaded(await pixelsOf(canvasOf(page, 'a', model)), model);
      const results = await compareAll(page, name);
      for (const model of MODELS)
        expect(results[model]!.passed, `${name} ${model}: ${results[model]!.failures.join('; ')}`).toBe(true);
      expect((await harnessEvents(page)).filter((e) => e.type === 'error')).toEqual([]);
    });
  }

  test('the same ES 3.00 program with the specular sign flipped fails against the reference', async ({ page }) => {
    await openHarness(page);
    await show(page, submissionShaders('own-es300-flipped-specular'), {
      light: { position: [0.5, 1, 6] },
      material: 'chrome',
    });
    const results = await compareAll(page, 'flipped specular', {
      light: { position: [0.5, 1, 6] },
      material: 'chrome',
    });
    expect(results.phong!.passed).toBe(false);
    expect(results.gouraud!.passed).toBe(false);
  });

  test('the panel moves a bound uniform: after light x and shininess change there, the program still matches the reference', async ({
    page,
  }) => {
    await openHarness(page);
    await renderInstances(page, [
      {
        id: 'a',
        geometry: 'bare-sphere',
        width: INSTANCE_WIDTH + 280,
        height: 400,
        props: { antialias: false, light: LIGHT, material: 'jade', shaders: submissionShaders('own-es300') },
      },
    ]);
    await waitReady(page, 'a');
    const before = await readViewportPixels(page, 'phong', '#a');
    const panel = page.locator('#a [data-shading-panel]');
    for (const [label, value] of [
      ['light x', '2'],
      ['shininess', '90'],
    ] as const) {
      const input = panel.getByLabel(label, { exact: true });
      await input.fill(value);
      await input.press('Enter');
    }
    await waitReady(page, 'a');
    const after = await readViewportPixels(page, 'phong', '#a');
    const jade = {
      ambient: [0.135, 0.2225, 0.1575] as const,
      diffuse: [0.54, 0.89, 0.63] as const,
      specular: [0.316228, 0.316228, 0.316228] as const,
      shininess: 90,
    };
    const frame = renderReferenceFrame({
      geometry: TEST_GEOMETRIES['bare-sphere'](),
      model: 'phong',
      width: after.width,
      height: after.height,
      light: { ...LIGHT, position: [2, 2, 4] },
      material: jade,
    });
    const result = compareWithReference(after, frame);
    expect(result.passed, result.failures.join('; ')).toBe(true);
    expect(compareWithReference(before, frame).passed, 'the picture before the change is not the new one').toBe(false);
  });
});

test.describe('the code that prepares student programs', () => {
  test('is fetched only for the shaders prop; until it has run the instance is not ready, and then it draws the program', async ({
    page,
  }) => {
    const fetched: string[] = [];
    let release = () => {};
    const held = new Promise<void>((resolve) => (release = resolve));
    await page.route(/prepareStudentShader[^/]*\.js(\?|$)/, async (route) => {
      fetched.push(route.request().url());
      await held;
      await route.continue();
    });
    await openHarness(page);
    await renderInstances(page, [
      {
        id: 'b',
        geometry: 'bare-sphere',
        width: INSTANCE_WIDTH,
        height: CELL.height,
        props: { antialias: false, controls: false },
      },
    ]);
    await waitReady(page, 'b');
    expect(fetched, 'an instance without the shaders prop does not fetch it').toEqual([]);

    const scene = { light: { position: [0.5, 1, 6] }, material: 'chrome' };
    const shaders = submissionShaders('own-es300-flipped-specular');
    await renderInstances(page, [
      {
        id: 'a',
        geometry: 'bare-sphere',
        width: INSTANCE_WIDTH,
        height: CELL.height,
        props: { antialias: false, controls: false, ...scene, shaders },
      },
    ]);
    await expect.poll(() => fetched.length, 'the shaders prop fetches it').toBe(1);
    // The mesh is drawn (with our shaders) while the code is held back; that picture must not count as ready.
    await expect.poll(async () => distinctColours(await pixelsOf(canvasOf(page, 'a', 'phong')))).toBeGreaterThan(8);
    await expect(instanceRoot(page, 'a')).toHaveAttribute('data-ready', 'false');
    release();
    await waitReady(page, 'a');
    const results = await compareAll(page, 'flipped specular, loaded late', scene);
    expect(results.phong!.passed, 'the student program is drawn, not ours').toBe(false);
    expect(results.gouraud!.passed, 'the student program is drawn, not ours').toBe(false);
    expect((await harnessEvents(page)).filter((e) => e.type === 'error')).toEqual([]);
  });
});

test.describe('errors of student programs', () => {
  test("an ES 1.00 flat shader's dFdx fails to compile: the driver's log on the user's own lines, in its own viewport", async ({
    page,
    allowConsoleErrors,
  }) => {
    allowConsoleErrors(/WebGL|shader|program/i);
    await openHarness(page);
    await show(page, submissionShaders('ntu-icg-s3131212'));
    const box = page.locator('#a [data-shading="flat"] [data-shading-error]');
    await expect(box).toHaveAttribute('data-shading-error', 'fragment');
    // The line of the fixture that calls dFdx, counted in the file as the student wrote it.
    const source = readFileSync(`${SUBMISSIONS_DIR}/ntu-icg-s3131212/flat.frag.glsl`, 'utf8').split('\n');
    const line = source.findIndex((text) => text.includes('dFdx(')) + 1;
    await expect(box).toContainText(`ERROR: 0:${line}: 'dFdx'`);
    await expect(box).toContainText(`> ${line} |     vec3 dx = dFdx(mvVertex);`);
    await expect(box).toContainText('WebGL2 offers no derivatives');
    const events = await harnessEvents(page);
    expect(events.filter((e) => e.type === 'error').map((e) => e.code)).toEqual(['SHADER_COMPILE']);
    // The real program's other models compile and draw (they are graded, and differ: another course's lighting).
    for (const model of ['gouraud', 'phong']) expectShaded(await pixelsOf(canvasOf(page, 'a', model)), model);
  });

  test('an unbound uniform and a uniform bound to the wrong type are a SHADER_BINDING error naming both, in that viewport only', async ({
    page,
  }) => {
    await openHarness(page);
    const shaders = submissionShaders('own-es300');
    const phong = shaders.phong!;
    const uniforms = { ...phong.bindings.uniforms, uShininess: 'ambient' } as Record<string, unknown>;
    delete uniforms.uKs;
    await show(page, { ...shaders, phong: { ...phong, bindings: { ...phong.bindings, uniforms } } });
    const box = page.locator('#a [data-shading="phong"] [data-shading-error]');
    await expect(box).toHaveAttribute('data-shading-error', 'binding');
    await expect(box).toContainText("Phong shading: the program's attributes and uniforms do not match its bindings.");
    await expect(box).toContainText('uniform vec3 uKs is not bound: add bindings.uniforms.uKs =');
    await expect(box).toContainText(
      "uniform float uShininess is bound to 'ambient', which is written as vec3 or vec4, not as float",
    );
    const events = (await harnessEvents(page)).filter((e) => e.type === 'error');
    expect(events.map((e) => e.code)).toEqual(['SHADER_BINDING']);
    for (const model of ['flat', 'gouraud']) expectShaded(await pixelsOf(canvasOf(page, 'a', model)), model);
    // Bound again, the message goes and the program draws.
    await show(page, shaders);
    await expect(box).toHaveCount(0);
    expectShaded(await pixelsOf(canvasOf(page, 'a', 'phong')), 'phong');
  });
});
