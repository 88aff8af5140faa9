// Helpers of the reference specs: the scenes, their geometry on the Node side and a diff picture. The comparison itself
// (mask and statistics) is shading-viewports/testing's, as a course uses it. Not a test file.
import { readFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { Quaternion, Vector3, type BufferGeometry } from 'three';
import type { MaterialPresetName } from '../../packages/shading-viewports/src/core/materialPresets';
import { parseCourseMesh } from '../../packages/shading-viewports/src/mesh/formats/courseJson/parseCourseMesh';
import { KEY_ROTATION_RADIANS } from '../../packages/shading-viewports/src/core/viewConstants';
import { TEST_GEOMETRIES, type TestGeometryName } from './harness/src/testGeometries';
/** An RGBA picture, top row first. */
export interface Pixels {
  width: number;
  height: number;
  data: ArrayLike<number>;
}

/** The shading models, left to right as the component draws them by default. */
export const MODELS = ['flat', 'gouraud', 'phong'] as const;

/** One picture to draw in both renderers. */
export interface ReferenceScene {
  name: string;
  geometry: TestGeometryName | 'teapot';
  /** The `scale` prop, when not [1, 1, 1]. */
  scale?: [number, number, number];
  /** Arrow keys pressed in each viewport before the comparison (each turns the model by KEY_ROTATION_RADIANS). */
  keys?: string[];
}

/** The scenes: the two test geometries, the course teapot, and the teapot under the normal-matrix lesson's scale. */
export const SCENES: ReferenceScene[] = [
  { name: 'sphere', geometry: 'sphere' },
  { name: 'cube', geometry: 'cube' },
  { name: 'cube, turned', geometry: 'cube', keys: ['ArrowRight', 'ArrowRight', 'ArrowDown', 'ArrowDown'] },
  { name: 'teapot', geometry: 'teapot' },
  { name: 'teapot, scaled', geometry: 'teapot', scale: [1.6, 0.6, 1] },
];

/** A light with the material it is shown on. */
export interface ReferenceLight {
  name: string;
  position: [number, number, number];
  color: string;
  material: MaterialPresetName;
}

/** Two lights: the default white one above right, and an orange one from the left. */
export const LIGHTS: ReferenceLight[] = [
  { name: 'white [3,4,5]', position: [3, 4, 5], color: '#ffffff', material: 'gold' },
  { name: '#ff8040 [-4,1,3]', position: [-4, 1, 3], color: '#ff8040', material: 'bronze' },
];

/** The geometry a scene shows, built in Node exactly as the harness page builds it. */
export function sceneGeometry(name: ReferenceScene['geometry']): BufferGeometry {
  if (name === 'teapot')
    return parseCourseMesh(
      JSON.parse(readFileSync('packages/shading-viewports/src/mesh/primitives/teapot.json', 'utf8')),
    );
  return TEST_GEOMETRIES[name]();
}

/**
 * The viewport's rotation after the arrow keys, computed as Viewport.tsx does: each key multiplies the current
 * rotation on the left by a turn about the screen's y (left/right) and then its x (up/down) axis.
 */
export function rotationAfterKeys(keys: readonly string[] = []): [number, number, number, number] {
  const arrows: Record<string, readonly [number, number]> = {
    ArrowLeft: [-1, 0],
    ArrowRight: [1, 0],
    ArrowUp: [0, -1],
    ArrowDown: [0, 1],
  };
  const current = new Quaternion();
  for (const key of keys) {
    const [yaw, pitch] = arrows[key] ?? [0, 0];
    const about = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), yaw * KEY_ROTATION_RADIANS);
    const delta = new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), pitch * KEY_ROTATION_RADIANS).multiply(about);
    current.copy(delta.multiply(current).normalize());
  }
  return [current.x, current.y, current.z, current.w];
}

/**
 * A PNG of three panels side by side: the GPU picture, the reference, and their difference (×16, red where more
 * than 2 levels off; blue where the mask leaves the pixel out).
 */
export function diffPng(gpu: Pixels, reference: ArrayLike<number>, mask: ArrayLike<number>): Buffer {
  const { width, height } = gpu;
  const png = new PNG({ width: width * 3, height });
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const p = y * width + x;
      const put = (panel: number, rgb: readonly number[]) => {
        const o = 4 * (y * width * 3 + panel * width + x);
        png.data[o] = rgb[0] as number;
        png.data[o + 1] = rgb[1] as number;
        png.data[o + 2] = rgb[2] as number;
        png.data[o + 3] = 255;
      };
      const a = [0, 1, 2].map((c) => gpu.data[4 * p + c] as number);
      const b = [0, 1, 2].map((c) => reference[4 * p + c] as number);
      put(0, a);
      put(1, b);
      const error = Math.max(...a.map((v, c) => Math.abs(v - b[c]!)));
      if (!mask[p]) put(2, [0, 0, 150]);
      else if (error > 2) put(2, [255, 0, 0]);
      else put(2, [Math.min(255, error * 16), Math.min(255, error * 16), Math.min(255, error * 16)]);
    }
  }
  return PNG.sync.write(png);
}
