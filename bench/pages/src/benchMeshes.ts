// The benchmark meshes: UV spheres with an exact triangle count (three's SphereGeometry has 2·w·(h−1) triangles,
// the pole rows being single triangles), with normals and uvs as a user's geometry would have them.
import { SphereGeometry, type BufferGeometry } from 'three';

const SEGMENTS: Record<number, readonly [number, number]> = {
  10_000: [100, 51],
  100_000: [500, 101],
  1_000_000: [1000, 501],
};

/** A unit sphere with `triangles` triangles (exactly, for the sizes the benchmark uses; about, otherwise). */
export function benchSphere(triangles: number): BufferGeometry {
  const rows = Math.max(2, Math.round(Math.sqrt(triangles / 4)));
  const [width, height] = SEGMENTS[triangles] ?? [2 * rows, rows + 1];
  return new SphereGeometry(1, width, height);
}

/** The number of triangles a geometry draws. */
export function triangleCount(geometry: BufferGeometry): number {
  const index = geometry.getIndex();
  return (index ? index.count : geometry.getAttribute('position').count) / 3;
}
