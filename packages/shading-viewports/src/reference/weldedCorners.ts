/**
 * Each triangle's three corners as numbers that are equal exactly when the corners are at the same position (an
 * indexed mesh may repeat a position, at a texture seam or a crease, under several vertex numbers): what tells two
 * triangles that touch from two surfaces that merely overlap on screen.
 */
export function weldedCorners(positions: ArrayLike<number>, indices: Uint32Array): Uint32Array {
  const vertexCount = positions.length / 3;
  const idOfVertex = new Uint32Array(vertexCount);
  const idOfPosition = new Map<string, number>();
  for (let v = 0; v < vertexCount; v++) {
    const key = `${positions[3 * v]},${positions[3 * v + 1]},${positions[3 * v + 2]}`;
    let id = idOfPosition.get(key);
    if (id === undefined) {
      id = idOfPosition.size;
      idOfPosition.set(key, id);
    }
    idOfVertex[v] = id;
  }
  const corners = new Uint32Array(indices.length);
  for (let i = 0; i < indices.length; i++) corners[i] = idOfVertex[indices[i] as number] as number;
  return corners;
}
