import { MeshError } from '../MeshError';

/** Default of `maxTriangles`. */
export const DEFAULT_MAX_TRIANGLES = 5_000_000;

/** Throws MESH_TOO_LARGE when a count (known before any big allocation) exceeds the limit. */
export function checkTriangleCount(triangles: number, maxTriangles: number | undefined, label: string): void {
  const limit = maxTriangles ?? DEFAULT_MAX_TRIANGLES;
  if (triangles > limit) {
    throw new MeshError(
      'MESH_TOO_LARGE',
      `${label} has ${triangles.toLocaleString('en-US')} triangles, more than maxTriangles = ${limit.toLocaleString('en-US')}; simplify the mesh (e.g. Blender's Decimate modifier) or raise maxTriangles.`,
    );
  }
}
