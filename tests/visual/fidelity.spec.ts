// Proves the course-facing tools in a real browser: student shaders graded with shading-viewports/testing against the
// reference renderer (a correct Phong passes, a wrong specular sign fails), compile, link and include errors shown in
// their own viewport with onError SHADER_COMPILE while the other viewports render, the debug views (normals as
// colour, wireframe, light marker) from props and from the panel, and the PNG export (toPNG and the panel's button).
// It does not grade Gouraud or flat student shaders, nor the export with antialiasing on.
import { PerspectiveCamera, Vector3 } from 'three';
import { renderReferenceFrame } from 'shading-viewports/reference';
import { compareWithReference, decodePng, readViewportPixels, waitForShadingReady } from 'shading-viewports/testing';
import type { Page } from '@playwright/test';
import { sceneGeometry } from './referenceScenes';
import {
  canvasOf,
  countDifferent,
  expect,
  expectShaded,
  harnessEvents,
  instanceRoot,
  openHarness,
  pixelsOf,
  renderInstances,
  rgbAt,
  test,
  waitReady,
  type Pixels,
} from './support';

// Three 320 px canvases and two 2 px gaps: whole pixels, so each screenshot pixel is one canvas pixel.
const WIDTH = 964;
const SIZE = 320;
const MODELS = ['flat', 'gouraud', 'phong'] as const;

const STUDENT_VERTEX = `// A student's Phong vertex shader: eye-space position and normal for the fragment stage.
out vec3 vPosition;
out vec3 vNormal;

void main() {
  vec4 p = modelViewMatrix * vec4(position, 1.0);
  vPosition = p.xyz;
  vNormal = normalMatrix * normal;
  gl_Position = projectionMatrix * p;
}
`;

/** A student's Phong fragment shader written from the slides; `reflection` is the line a student may get wrong. */
const studentFragment = (reflection: string) => `uniform vec3 uLightPosition;
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uDiffuse;
uniform vec3 uSpecular;
uniform float uShininess;
in vec3 vPosition;
in vec3 vNormal;
out vec4 fragColor;

void main() {
  vec3 N = normalize(vNormal);
  vec3 L = normalize((viewMatrix * vec4(uLightPosition, 1.0)).xyz - vPosition);
  vec3 V = normalize(-vPosition);
  vec3 R = ${reflection};
  float lambert = dot(N, L);
  vec3 colour = uAmbient + uLightColor * uDiffuse * max(lambert, 0.0);
  if (lambert > 0.0) colour += uLightColor * uSpecular * pow(max(dot(R, V), 0.0), uShininess);
  fragColor = vec4(clamp(colour, 0.0, 1.0), 1.0);
}
`;
const CORRECT = { vertexShader: STUDENT_VERTEX, fragmentShader: studentFragment('reflect(-L, N)') };
const WRONG_SPECULAR_SIGN = { vertexShader: STUDENT_VERTEX, fragmentShader: studentFragment('reflect(L, N)') };

// A student who calls the package's own lighting model through its includes.
const WITH_INCLUDES = {
  vertexShader: STUDENT_VERTEX,
  fragmentShader: `#include "lighting.glsl"
#include "light.glsl"
in vec3 vPosition;
in vec3 vNormal;
out vec4 fragColor;

void main() {
  fragColor = vec4(phongLighting(normalize(vNormal), vPosition, lightPositionEye()), 1.0);
}
`,
};

// Line 7 uses a name that exists nowhere.
const UNDECLARED = {
  vertexShader: STUDENT_VERTEX,
  fragmentShader: `#include "lighting.glsl"
in vec3 vPosition;
in vec3 vNormal;
out vec4 fragColor;

void main() {
  fragColor = vec4(colour, 1.0);
}
`,
};

const LIGHT = { position: [3, 4, 5] as [number, number, number], color: '#ffffff' };

const instance = (id: string, geometry: 'sphere' | 'cube' | 'teapot', props: Record<string, unknown> = {}) => ({
  id,
  geometry,
  width: WIDTH,
  props: { antialias: false, controls: false, light: LIGHT, material: 'gold', ...props },
});

/** The reference frame of `model` for a harness geometry at the default view. */
function reference(geometry: 'sphere' | 'teapot', model: (typeof MODELS)[number], light = LIGHT) {
  return renderReferenceFrame({
    geometry: sceneGeometry(geometry),
    model,
    light,
    material: 'gold',
    width: SIZE,
    height: SIZE,
  });
}

/** Pixels of one viewport of instance `id`, read through shading-viewports/testing. */
const viewport = (page: Page, id: string, model: string) =>
  readViewportPixels(page, model as (typeof MODELS)[number], `#${id}`);

function count(
  image: { width: number; height: number; data: ArrayLike<number> },
  rgb: readonly [number, number, number],
): number {
  let n = 0;
  for (let i = 0; i < image.width * image.height; i++) {
    if (image.data[4 * i] === rgb[0] && image.data[4 * i + 1] === rgb[1] && image.data[4 * i + 2] === rgb[2]) n++;
  }
  return n;
}

test.describe('student shaders graded against the reference', () => {
  test("readViewportPixels reads the canvas's own pixels: a decoded screenshot's, but for the label drawn over the canvas", async ({
    page,
  }) => {
    await openHarness(page);
    await renderInstances(page, [instance('a', 'teapot')]);
    await waitForShadingReady(page, '#a');
    await expect(instanceRoot(page, 'a')).toHaveAttribute('data-ready', 'true');
    for (const model of MODELS) {
      const ours = await viewport(page, 'a', model);
      const theirs = await pixelsOf(canvasOf(page, 'a', model));
      expect([ours.width, ours.height]).toEqual([SIZE, SIZE]);
      // The model's name is an element over the canvas: in the screenshot, not in the canvas's pixels.
      const canvasBox = (await canvasOf(page, 'a', model).boundingBox())!;
      const label = (await page
        .locator(`#a [data-shading="${model}"]`)
        .getByText(/^(Flat|Gouraud|Phong)$/)
        .boundingBox())!;
      const under = (x: number, y: number) =>
        x >= label.x - canvasBox.x - 3 &&
        x <= label.x - canvasBox.x + label.width + 3 &&
        y >= label.y - canvasBox.y - 3 &&
        y <= label.y - canvasBox.y + label.height + 3;
      let differing = 0;
      let underLabel = 0;
      for (let p = 0; p < SIZE * SIZE; p++) {
        const same = [0, 1, 2].every((c) => ours.data[4 * p + c] === theirs.data[4 * p + c]);
        if (same) continue;
        if (under(p % SIZE, Math.floor(p / SIZE))) underLabel++;
        else differing++;
      }
      expect(differing, `${model}: pixels that differ outside the label`).toBe(0);
      expect(underLabel, `${model}: the label is in the screenshot only`).toBeGreaterThan(20);
    }
  });

  test('a correct student Phong shader passes; the same with the wrong specular sign fails', async ({ page }) => {
    await openHarness(page);
    for (const geometry of ['sphere', 'teapot'] as const) {
      await renderInstances(page, [
        instance('good', geometry, { shaders: { phong: CORRECT } }),
        instance('bad', geometry, { shaders: { phong: WRONG_SPECULAR_SIGN } }),
      ]);
      const frame = reference(geometry, 'phong');
      const good = compareWithReference(await viewport(page, 'good', 'phong'), frame);
      const bad = compareWithReference(await viewport(page, 'bad', 'phong'), frame);
      console.log(
        `${geometry}: correct student Phong: mean ${good.meanError.toFixed(3)}, off ${(100 * good.offFraction).toFixed(3)} %, max ${good.worstError}, ${good.compared} px`,
      );
      console.log(
        `${geometry}: wrong specular sign:   mean ${bad.meanError.toFixed(3)}, off ${(100 * bad.offFraction).toFixed(3)} %, max ${bad.worstError}: ${bad.failures.join('; ')}`,
      );
      expect(good.failures).toEqual([]);
      expect(good.passed).toBe(true);
      expect(bad.passed).toBe(false);
      expect(bad.offFraction).toBeGreaterThan(0.01);
      // The other viewports keep the built-in shaders.
      const flat = compareWithReference(await viewport(page, 'good', 'flat'), reference(geometry, 'flat'), {
        sameTriangle: true,
      });
      expect(flat.passed, flat.failures.join('; ')).toBe(true);
    }
    expect((await harnessEvents(page)).filter((e) => e.type === 'error')).toEqual([]);
  });

  test("a student shader can call the package's phongLighting through its includes", async ({ page }) => {
    await openHarness(page);
    await renderInstances(page, [instance('a', 'sphere', { shaders: { phong: WITH_INCLUDES } })]);
    const result = compareWithReference(await viewport(page, 'a', 'phong'), reference('sphere', 'phong'));
    expect(result.passed, result.failures.join('; ')).toBe(true);
  });

  test('a compile error shows the log in its viewport and fires SHADER_COMPILE; the other viewports keep rendering', async ({
    page,
  }) => {
    await openHarness(page);
    await renderInstances(page, [instance('a', 'sphere', { shaders: { phong: UNDECLARED } })]);
    await waitReady(page, 'a');
    const message = page.locator('#a [data-shading="phong"] [data-shading-error]');
    await expect(message).toBeVisible();
    // The driver's own line, its number counted in what the student wrote (the include does not shift it).
    await expect(message).toContainText(/ERROR: 0:7: 'colour' : undeclared identifier/);
    await expect(message).toContainText('fragmentShader, line 7:');
    await expect(message).toContainText('>  7 |   fragColor = vec4(colour, 1.0);');
    await expect(message).toHaveAttribute('data-shading-error', 'fragment');
    await expect(
      page.locator('#a [data-shading="flat"] [data-shading-error], #a [data-shading="gouraud"] [data-shading-error]'),
    ).toHaveCount(0);
    for (const model of ['flat', 'gouraud'] as const) expectShaded(await pixelsOf(canvasOf(page, 'a', model)), model);
    const events = (await harnessEvents(page)).filter((e) => e.type === 'error');
    expect(events.map((e) => e.code)).toEqual(['SHADER_COMPILE']);
    expect(events[0]!.message).toContain("'colour' : undeclared identifier");
    // Under the message the failing viewport shows the background, not a stale or half-drawn mesh.
    await message.evaluate((element) => ((element as HTMLElement).style.visibility = 'hidden'));
    const phong = await pixelsOf(canvasOf(page, 'a', 'phong'));
    expect(rgbAt(phong, SIZE / 2, SIZE / 2)).toEqual([0x26, 0x26, 0x26]);
    expect(
      countDifferent(phong, { ...phong, data: Buffer.alloc(phong.data.length, 0x26) }, 0) - 26 * 90,
      'only the label over the background',
    ).toBeLessThanOrEqual(0);
    await message.evaluate((element) => ((element as HTMLElement).style.visibility = ''));

    // Fixed: the message goes and the picture is right again, with no second report.
    await renderInstances(page, [instance('a', 'sphere', { shaders: { phong: CORRECT } })]);
    await expect(message).toHaveCount(0);
    const fixed = compareWithReference(await viewport(page, 'a', 'phong'), reference('sphere', 'phong'));
    expect(fixed.passed, fixed.failures.join('; ')).toBe(true);
    expect((await harnessEvents(page)).filter((e) => e.type === 'error')).toHaveLength(1);
  });

  test('link errors, vertex errors and unknown includes are reported the same way', async ({ page }) => {
    await openHarness(page);
    const linkError = {
      vertexShader: STUDENT_VERTEX,
      fragmentShader: 'in vec3 vMissing;\nout vec4 fragColor;\nvoid main() { fragColor = vec4(vMissing, 1.0); }\n',
    };
    const vertexError = {
      vertexShader: 'void main() {\n  gl_Position = vec4(position, 1.0)\n}\n',
      fragmentShader: CORRECT.fragmentShader,
    };
    const missingInclude = {
      vertexShader: STUDENT_VERTEX,
      fragmentShader: '#include "lightning.glsl"\nout vec4 fragColor;\nvoid main() { fragColor = vec4(1.0); }\n',
    };
    await renderInstances(page, [
      instance('link', 'cube', { shaders: { gouraud: linkError } }),
      instance('vertex', 'cube', { shaders: { flat: vertexError } }),
      instance('include', 'cube', { shaders: { phong: missingInclude } }),
    ]);
    const cases = [
      { id: 'link', model: 'gouraud', stage: 'link', text: /did not link/ },
      { id: 'vertex', model: 'flat', stage: 'vertex', text: /vertexShader did not compile[\s\S]*ERROR: 0:3:/ },
      { id: 'include', model: 'phong', stage: 'include', text: /line 1: unknown include "lightning\.glsl"/ },
    ];
    for (const { id, model, stage, text } of cases) {
      await waitReady(page, id);
      const message = page.locator(`#${id} [data-shading="${model}"] [data-shading-error]`);
      await expect(message).toHaveAttribute('data-shading-error', stage);
      await expect(message).toContainText(text);
      for (const other of MODELS.filter((m) => m !== model))
        expectShaded(await pixelsOf(canvasOf(page, id, other)), `${id} ${other}`);
    }
    const events = await harnessEvents(page);
    for (const { id } of cases)
      expect(
        events.filter((e) => e.id === id && e.type === 'error').map((e) => e.code),
        id,
      ).toEqual(['SHADER_COMPILE']);
  });
});

/** Screenshots of all three viewports of instance `id` once it is ready. */
async function pictures(page: Page, id: string): Promise<Record<string, Pixels>> {
  await waitReady(page, id);
  const out: Record<string, Pixels> = {};
  for (const model of MODELS) out[model] = await pixelsOf(canvasOf(page, id, model));
  return out;
}

/** Where a world-space point lands in a viewport at the default view (camera on +Z at distance 3, fov 45°). */
function projectToPixel(point: readonly [number, number, number]): [number, number] {
  const camera = new PerspectiveCamera(45, 1, 0.1, 100);
  camera.position.set(0, 0, 3);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  const ndc = new Vector3(...point).project(camera);
  return [Math.floor(((ndc.x + 1) / 2) * SIZE), Math.floor(((1 - ndc.y) / 2) * SIZE)];
}

test.describe('debug views', () => {
  test('normals as colour: the eye-space normal N * 0.5 + 0.5 in every model; off gives the lit picture back', async ({
    page,
  }) => {
    await openHarness(page);
    await renderInstances(page, [instance('a', 'sphere')]);
    const lit = await pictures(page, 'a');
    const all = { normals: true };
    const ready = await renderInstances(page, [
      instance('a', 'sphere', { debug: { flat: all, gouraud: all, phong: all } }),
    ]);
    expect(ready.a, 'data-ready turns "false" in the commit that changes a debug view').toBe('false');
    const normals = await pictures(page, 'a');
    for (const model of MODELS) {
      const image = normals[model]!;
      expectShaded(image, model);
      // The centre of the sphere faces the camera: N = (0, 0, 1) → (128, 128, 255), give or take the facet (flat).
      const [r, g, b] = rgbAt(image, SIZE / 2, SIZE / 2);
      expect(Math.abs(r - 128), `${model} red`).toBeLessThanOrEqual(model === 'flat' ? 10 : 3);
      expect(Math.abs(g - 128), `${model} green`).toBeLessThanOrEqual(model === 'flat' ? 10 : 3);
      expect(b, `${model} blue`).toBeGreaterThanOrEqual(250);
      // Right of the centre the normal turns to +x (more red), above it to +y (more green).
      expect(rgbAt(image, SIZE / 2 + 80, SIZE / 2)[0], `${model} right`).toBeGreaterThan(180);
      expect(rgbAt(image, SIZE / 2, SIZE / 2 - 80)[1], `${model} top`).toBeGreaterThan(180);
      expect(countDifferent(image, lit[model]!, 2), model).toBeGreaterThan(image.width * image.height * 0.2);
    }
    // Gouraud interpolates the mapped vertex normals; Phong re-normalises per pixel: close, not equal.
    expect(countDifferent(normals.gouraud!, normals.phong!, 0)).toBeGreaterThan(0);
    await renderInstances(page, [instance('a', 'sphere', { debug: {} })]);
    const back = await pictures(page, 'a');
    for (const model of MODELS) expect(countDifferent(back[model]!, lit[model]!, 0), model).toBe(0);
  });

  test('wireframe: black edges over the shaded mesh, hidden behind it where they face away', async ({ page }) => {
    await openHarness(page);
    await renderInstances(page, [instance('a', 'sphere')]);
    const plain = await pictures(page, 'a');
    for (const model of MODELS) expect(count(plain[model]!, [0, 0, 0]), model).toBe(0);
    await renderInstances(page, [
      instance('a', 'sphere', {
        debug: { flat: { wireframe: true }, gouraud: { wireframe: true }, phong: { wireframe: true } },
      }),
    ]);
    const wired = await pictures(page, 'a');
    for (const model of MODELS) {
      const edges = count(wired[model]!, [0, 0, 0]);
      const sphere = SIZE * SIZE - count(plain[model]!, [0x26, 0x26, 0x26]);
      console.log(
        `wireframe ${model}: ${edges} black pixels, ${((100 * edges) / sphere).toFixed(1)} % of the sphere's`,
      );
      // Measured: 21 % of the sphere's pixels. Without the polygon offset about half of them lose the depth test to
      // their own triangles (12 %); drawn without the depth test the back half shows through (47 %).
      expect(edges / sphere, `${model}: the front edges are drawn whole`).toBeGreaterThan(0.17);
      expect(edges / sphere, `${model}: the back edges are hidden`).toBeLessThan(0.3);
      // Between the edges the shading is unchanged (the mesh only moved back in depth).
      const changed = countDifferent(wired[model]!, plain[model]!, 0);
      expect(changed - edges, model).toBeLessThan(edges * 0.2);
    }
  });

  test('light marker: a yellow square where the light is, fixed in world space while the model turns', async ({
    page,
  }) => {
    await openHarness(page);
    const position: [number, number, number] = [0.5, 0.4, 1.6];
    const light = { position, color: '#ffffff' };
    await renderInstances(page, [instance('a', 'sphere', { light })]);
    const plain = await pictures(page, 'a');
    for (const model of MODELS) expect(count(plain[model]!, [255, 255, 0]), model).toBe(0);
    await renderInstances(page, [
      instance('a', 'sphere', { light, debug: { phong: { light: true }, flat: { light: true } } }),
    ]);
    const marked = await pictures(page, 'a');
    const [x, y] = projectToPixel(position);
    for (const model of ['flat', 'phong']) {
      expect(rgbAt(marked[model]!, x, y), `${model} at the light's projection (${x}, ${y})`).toEqual([255, 255, 0]);
      expect(count(marked[model]!, [255, 255, 0]), model).toBeGreaterThan(60);
    }
    expect(count(marked.gouraud!, [255, 255, 0]), 'gouraud has no marker').toBe(0);
    await canvasOf(page, 'a', 'phong').focus();
    for (const key of ['ArrowRight', 'ArrowRight', 'ArrowDown']) await page.keyboard.press(key);
    const turned = await pictures(page, 'a');
    expect(countDifferent(turned.phong!, marked.phong!, 2), 'the model turned').toBeGreaterThan(500);
    expect(rgbAt(turned.phong!, x, y), 'the marker stayed').toEqual([255, 255, 0]);
  });

  test('the panel has a folder of debug views per model; a checkbox changes only its own viewport', async ({
    page,
  }) => {
    await openHarness(page);
    await renderInstances(page, [
      { ...instance('a', 'sphere'), props: { ...instance('a', 'sphere').props, controls: true }, width: 1240 },
    ]);
    const before = await pictures(page, 'a');
    await page.locator('#a [data-shading-panel]').getByText('debug gouraud', { exact: true }).click();
    const checkbox = page.locator('#a [data-shading-panel] input[type="checkbox"][id*="gouraudNormals"]');
    await page
      .locator(`#a [data-shading-panel] label[for="${await checkbox.getAttribute('id')}"]`)
      .first()
      .click();
    await expect(checkbox).toBeChecked();
    await expect(instanceRoot(page, 'a')).toHaveAttribute('data-ready', 'true');
    const after = await pictures(page, 'a');
    expect(MODELS.filter((m) => countDifferent(before[m]!, after[m]!, 0) > 0)).toEqual(['gouraud']);
    expect(rgbAt(after.gouraud!, SIZE / 2, SIZE / 2)[2]).toBeGreaterThanOrEqual(250);
  });

  test("the panel lists debug folders for the instance's own models only, and follows a change of models", async ({
    page,
  }) => {
    await openHarness(page);
    const withModels = (models: string[]) => ({
      ...instance('a', 'sphere'),
      props: { ...instance('a', 'sphere').props, controls: true, models },
      width: 1240,
    });
    const folders = page.locator('#a [data-shading-panel]').getByText(/^debug (flat|gouraud|phong)$/);
    await renderInstances(page, [withModels(['phong'])]);
    await waitReady(page, 'a');
    await expect(folders).toHaveText(['debug phong']);
    // The user's own panel change survives the change of models.
    const lightX = page.locator('#a [data-shading-panel]').getByLabel('light x', { exact: true });
    await lightX.fill('-7');
    await lightX.press('Enter');
    await renderInstances(page, [withModels(['flat', 'phong'])]);
    await waitReady(page, 'a');
    await expect(folders).toHaveText(['debug flat', 'debug phong']);
    await expect(lightX).toHaveValue('-7.0');
  });
});

test.describe('PNG export', () => {
  /** The export of instance `id` through its ref, decoded. */
  async function exported(page: Page, id: string, options?: unknown) {
    const base64 = await page.evaluate(({ id: which, options: o }) => window.harness.toPNG(which, o), { id, options });
    expect(base64.startsWith('error:'), base64).toBe(false);
    return decodePng(Buffer.from(base64, 'base64'));
  }

  function crop(image: { width: number; data: ArrayLike<number> }, x0: number, width: number, height: number): Pixels {
    const data = Buffer.alloc(width * height * 4);
    for (let y = 0; y < height; y++)
      for (let x = 0; x < width * 4; x++)
        data[y * width * 4 + x] = image.data[(y * image.width + x0) * 4 + x] as number;
    return { width, height, data };
  }

  /** Pixels that differ, leaving out the top-left corner where the on-screen label is drawn over the canvas. */
  function differentOutsideLabel(a: Pixels, b: Pixels): number {
    let n = 0;
    for (let y = 0; y < a.height; y++) {
      for (let x = 0; x < a.width; x++) {
        if (y < 26 && x < 90) continue;
        const i = 4 * (y * a.width + x);
        if (a.data[i] !== b.data[i] || a.data[i + 1] !== b.data[i + 1] || a.data[i + 2] !== b.data[i + 2]) n++;
      }
    }
    return n;
  }

  test('toPNG: the viewports side by side at canvas resolution, labelled; scale 2 draws them again twice as large', async ({
    page,
  }) => {
    await openHarness(page);
    await renderInstances(page, [instance('a', 'teapot', { debug: { flat: { wireframe: true } } })]);
    const screen = await pictures(page, 'a');
    const one = await exported(page, 'a', { labels: false });
    expect([one.width, one.height]).toEqual([3 * SIZE + 2 * 2, SIZE]);
    MODELS.forEach((model, i) => {
      const cell = crop(one, i * (SIZE + 2), SIZE, SIZE);
      expect(differentOutsideLabel(cell, screen[model]!), `${model}: export equals the canvas`).toBe(0);
    });
    // The gap between the viewports is black.
    expect(rgbAt(crop(one, SIZE, 2, SIZE), 0, 100)).toEqual([0, 0, 0]);

    const labelled = await exported(page, 'a');
    MODELS.forEach((model, i) => {
      const cell = crop(labelled, i * (SIZE + 2), SIZE, SIZE);
      expect(
        countDifferent(crop(labelled, i * (SIZE + 2), 90, 26), crop(one, i * (SIZE + 2), 90, 26), 40),
        `${model} has a label`,
      ).toBeGreaterThan(20);
      expect(
        differentOutsideLabel(cell, crop(one, i * (SIZE + 2), SIZE, SIZE)),
        `${model}: the label changes only its corner`,
      ).toBe(0);
    });

    const two = await exported(page, 'a', { scale: 2, labels: false });
    expect([two.width, two.height]).toEqual([3 * 2 * SIZE + 2 * 4, 2 * SIZE]);
    MODELS.forEach((model, i) => {
      // Each 2x2 block of the large picture against the pixel it refines: close away from edges.
      const small = screen[model]!;
      let far = 0;
      for (let y = 40; y < SIZE; y++) {
        for (let x = 0; x < SIZE; x++) {
          const s = rgbAt(small, x, y);
          const big = (2 * y * two.width + i * (2 * SIZE + 4) + 2 * x) * 4;
          if (Math.abs((two.data[big] as number) - s[0]) > 24) far++;
        }
      }
      expect(far, `${model}: the large picture shows the same scene`).toBeLessThan(SIZE * SIZE * 0.03);
    });
    expectShaded({ width: two.width, height: two.height, data: Buffer.from(two.data) }, 'scale 2');
    // The canvases themselves are untouched by the export.
    const after = await pictures(page, 'a');
    for (const model of MODELS) expect(countDifferent(after[model]!, screen[model]!, 0), model).toBe(0);
  });

  test("toPNG shows a failed student shader's message over its viewport, as the page does", async ({ page }) => {
    await openHarness(page);
    await renderInstances(page, [instance('a', 'sphere', { shaders: { phong: UNDECLARED } })]);
    await waitReady(page, 'a');
    await expect(page.locator('#a [data-shading="phong"] [data-shading-error]')).toBeVisible();
    const screen = await pictures(page, 'a');
    const image = await exported(page, 'a', { labels: false });
    const phong = crop(image, 2 * (SIZE + 2), SIZE, SIZE);
    // The box (6 px in from the sides and bottom, 26 px from the top): dark red at 0.94 over the 0x262626 background.
    const expected = [
      Math.round(60 * 0.94 + 0x26 * 0.06),
      Math.round(12 * 0.94 + 0x26 * 0.06),
      Math.round(12 * 0.94 + 0x26 * 0.06),
    ];
    for (const [x, y] of [
      [SIZE - 12, SIZE - 12],
      [12, SIZE - 12],
    ] as const) {
      rgbAt(phong, x, y).forEach((v, c) =>
        expect(Math.abs(v - expected[c]!), `box at (${x}, ${y})`).toBeLessThanOrEqual(2),
      );
    }
    expect(rgbAt(phong, 3, SIZE / 2), 'the background outside the box').toEqual([0x26, 0x26, 0x26]);
    // The message's text: light pixels inside the box.
    let light = 0;
    for (let y = 26; y < 80; y++) for (let x = 6; x < SIZE - 6; x++) if (rgbAt(phong, x, y)[0] > 200) light++;
    expect(light, 'text in the box').toBeGreaterThan(100);
    for (const [i, model] of (['flat', 'gouraud'] as const).entries()) {
      expect(
        differentOutsideLabel(crop(image, i * (SIZE + 2), SIZE, SIZE), screen[model]!),
        `${model}: export equals the canvas`,
      ).toBe(0);
    }
  });

  test('toPNG refuses bad options with a sentence; the panel button downloads shading-viewports.png', async ({
    page,
  }) => {
    await openHarness(page);
    await renderInstances(page, [
      { ...instance('a', 'sphere'), props: { ...instance('a', 'sphere').props, controls: true }, width: 1240 },
    ]);
    await waitReady(page, 'a');
    expect(await page.evaluate(() => window.harness.toPNG('a', { scale: -1 }))).toBe(
      'error: toPNG: scale must be a positive number (1 = the canvas resolution), got -1',
    );
    expect(await page.evaluate(() => window.harness.toPNG('a', { labels: 'yes' }))).toMatch(
      /^error: toPNG: labels must be true or false/,
    );
    const download = page.waitForEvent('download');
    await page.locator('#a [data-shading-panel]').getByRole('button', { name: 'export PNG' }).click();
    const file = await download;
    expect(file.suggestedFilename()).toBe('shading-viewports.png');
    const stream = await file.createReadStream();
    const chunks: Buffer[] = [];
    for await (const chunk of stream) chunks.push(chunk as Buffer);
    const png = await decodePng(Buffer.concat(chunks));
    expect(png.height).toBe(
      await canvasOf(page, 'a', 'flat').evaluate((canvas) => (canvas as HTMLCanvasElement).height),
    );
    expect(png.width).toBeGreaterThan(3 * png.height);
  });
});
