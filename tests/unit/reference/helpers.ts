// Shared helpers of the reference-renderer unit tests: small geometries and image comparisons. Not a test file.
import { BufferAttribute, BufferGeometry } from 'three';

/** A non-indexed geometry from triangles given as 9 numbers each (x, y, z of three corners), all normals `normal`. */
export function trianglesGeometry(triangles: number[][], normal: [number, number, number] = [0, 0, 1]): BufferGeometry {
  const positions = new Float32Array(triangles.flat());
  const normals = new Float32Array(positions.length);
  for (let i = 0; i < normals.length; i += 3) normals.set(normal, i);
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(positions, 3));
  geometry.setAttribute('normal', new BufferAttribute(normals, 3));
  return geometry;
}

/** RGB of pixel (x, y) of an RGBA image. */
export function rgbAt(pixels: Uint8ClampedArray, width: number, x: number, y: number): [number, number, number] {
  const i = 4 * (y * width + x);
  return [pixels[i] as number, pixels[i + 1] as number, pixels[i + 2] as number];
}

/** How many pixels of two same-sized RGBA images differ by more than `tolerance` in some channel. */
export function countDifferent(a: Uint8ClampedArray, b: Uint8ClampedArray, tolerance = 0): number {
  let count = 0;
  for (let i = 0; i < a.length; i += 4) {
    if ([0, 1, 2].some((c) => Math.abs((a[i + c] as number) - (b[i + c] as number)) > tolerance)) count++;
  }
  return count;
}

/** The largest difference of one channel between two same-sized RGBA images. */
export function maxDifference(a: Uint8ClampedArray, b: Uint8ClampedArray): number {
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs((a[i] as number) - (b[i] as number)));
  return worst;
}
