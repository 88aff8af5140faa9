// Proves the pictures are *right*: pixels of every viewport equal the course's lighting equation computed in Node
// (ray through the pixel centre, per face / per vertex / per fragment), for several lights and materials, and the
// three models differ. It does not compare whole images to a reference renderer.
import { MATERIAL_PRESETS, type PhongMaterial } from '../../packages/shading-viewports/src/core/materialPresets';
import { parseColor } from '../../packages/shading-viewports/src/core/parseColor';
import { expectedPixel } from '../oracles/expectedPixel';
import { TEST_GEOMETRIES, type TestGeometryName } from './harness/src/testGeometries';
import {
  canvasOf,
  countDifferent,
  expect,
  expectShaded,
  openHarness,
  pixelsOf,
  renderInstances,
  rgbAt,
  test,
  waitReady,
} from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;
// Three 320 px canvases and two 2 px gaps: whole pixels, so each screenshot pixel is one canvas pixel.
const WIDTH = 964;
const shiny: PhongMaterial = {
  ambient: [0.05, 0.05, 0.1],
  diffuse: [0.2, 0.4, 0.8],
  specular: [0.9, 0.9, 0.9],
  shininess: 20,
};

interface Scene {
  name: string;
  geometry: TestGeometryName;
  light: [number, number, number];
  lightColor: string;
  material: keyof typeof MATERIAL_PRESETS | PhongMaterial;
}

const SCENES: Scene[] = [
  { name: 'default light, gold', geometry: 'sphere', light: [3, 4, 5], lightColor: '#ffffff', material: 'gold' },
  {
    name: 'light on the camera axis, shiny blue',
    geometry: 'sphere',
    light: [0, 0, 10],
    lightColor: '#ffffff',
    material: shiny,
  },
  {
    name: 'coloured light from the left, bronze',
    geometry: 'sphere',
    light: [-4, 1, 3],
    lightColor: '#ff8040',
    material: 'bronze',
  },
  { name: 'cube face, light above', geometry: 'cube', light: [1, 3, 4], lightColor: '#ffffff', material: 'silver' },
];

// Sample points as fractions of the canvas: the centre and a ring around it, all on the mesh.
const SAMPLES: Array<[number, number]> = [
  [0.5, 0.5],
  [0.42, 0.45],
  [0.58, 0.45],
  [0.45, 0.6],
  [0.56, 0.57],
];

for (const scene of SCENES) {
  test(`pixels equal the lighting equation: ${scene.name}`, async ({ page }) => {
    await openHarness(page);
    const material = typeof scene.material === 'string' ? MATERIAL_PRESETS[scene.material] : scene.material;
    await renderInstances(page, [
      {
        id: 'a',
        geometry: scene.geometry,
        width: WIDTH,
        props: {
          antialias: false,
          controls: false,
          light: { position: scene.light, color: scene.lightColor },
          material: typeof scene.material === 'string' ? scene.material : scene.material,
        },
      },
    ]);
    await waitReady(page, 'a');
    const geometry = TEST_GEOMETRIES[scene.geometry]();
    let checked = 0;
    for (const model of MODELS) {
      const image = await pixelsOf(canvasOf(page, 'a', model));
      expectShaded(image, model);
      const expectAt = (x: number, y: number) =>
        expectedPixel({
          geometry,
          model,
          light: scene.light,
          lightColor: parseColor(scene.lightColor)!,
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
        if (model === 'flat' && neighbours.some((n) => n?.face !== expected!.face)) {
          // The sphere is built so that its centre pixel is inside a face; the cube's diagonal runs through it.
          if (scene.geometry === 'sphere')
            expect([fx, fy], 'the centre pixel must be inside a face').not.toEqual([0.5, 0.5]);
          continue;
        }
        const actual = rgbAt(image, x, y);
        const worst = Math.max(...actual.map((c, i) => Math.abs(c - expected!.rgb[i]!)));
        expect(worst, `${model} at (${x}, ${y}): got ${actual}, equation gives ${expected!.rgb}`).toBeLessThanOrEqual(
          2,
        );
        checked++;
      }
    }
    expect(checked).toBeGreaterThanOrEqual(12);
  });
}

test('the three models give different pictures of the same sphere', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [
    { id: 'a', geometry: 'sphere', width: WIDTH, props: { antialias: false, controls: false } },
  ]);
  await waitReady(page, 'a');
  const [flat, gouraud, phong] = await Promise.all(MODELS.map((model) => pixelsOf(canvasOf(page, 'a', model))));
  const total = flat!.width * flat!.height;
  // The sphere covers about a fifth of the canvas; each pair of models must differ on a good part of it.
  for (const [a, b, names] of [
    [flat, gouraud, 'flat/gouraud'],
    [gouraud, phong, 'gouraud/phong'],
    [flat, phong, 'flat/phong'],
  ] as const) {
    expect(countDifferent(a!, b!, 2), names).toBeGreaterThan(total * 0.01);
  }
});
