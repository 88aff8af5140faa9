/**
 * The axis-aligned bounding box of `positions` (x, y, z per point) as `[minX, minY, minZ, maxX, maxY, maxZ]`, and the
 * length of its diagonal. The one bounding box of the mesh code: the weld grid of the creased normals, the threshold of a
 * degenerate triangle and a point cloud's centre read it. Not three's Box3: creased normals read the corners from a
 * typed array in their hot loop, measured 10 % faster than from a Box3's vectors, and stay free of three.
 */
export function positionBounds(positions: ArrayLike<number>): Float64Array {
  let minX = Infinity,
    minY = Infinity,
    minZ = Infinity,
    maxX = -Infinity,
    maxY = -Infinity,
    maxZ = -Infinity;
  for (let i = 0; i + 2 < positions.length; i += 3) {
    const x = positions[i] as number,
      y = positions[i + 1] as number,
      z = positions[i + 2] as number;
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
    if (z < minZ) minZ = z;
    if (z > maxZ) maxZ = z;
  }
  return Float64Array.of(minX, minY, minZ, maxX, maxY, maxZ);
}

/** The length of the diagonal of a box from positionBounds; 0 for the box of no points. */
export function boundsDiagonal(bounds: Float64Array): number {
  const [minX, minY, minZ, maxX, maxY, maxZ] = bounds as unknown as [number, number, number, number, number, number];
  return minX <= maxX ? Math.hypot(maxX - minX, maxY - minY, maxZ - minZ) : 0;
}
