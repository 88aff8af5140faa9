/**
 * Area-weighted vertex normals that stay smooth across split vertices and texture seams and hard across creases.
 *
 * Why not three's BufferGeometryUtils: `toCreasedNormals` gives every face the same weight whatever its area,
 * welds positions on a fixed 0.01-unit grid (a mesh modelled in metres at millimetre detail collapses) and returns
 * a non-indexed geometry (three vertices per triangle); `mergeVertices` hashes every vertex into a string, which
 * takes seconds on a million triangles. This is the same algorithm (faces bucketed by welded position, a face only
 * contributes to a corner when it is within the crease angle of that corner's face), with the weld grid relative to
 * the mesh size, area weights, and an indexed result.
 *
 * Steps: (1) every vertex gets a position id (equal positions, to a millionth of the bounding-box diagonal, share
 * one); (2) vertices with equal position id and bit-identical uv (and colour, when the mesh has colours) are welded,
 * so a mesh split at every face (STL, many OBJ) becomes connected while uv and colour seams keep both sides; (3) degenerate triangles are dropped; (4) each
 * corner's normal sums the area-weighted normals of the faces around its position that are within the crease
 * angle of its own face, so all corners at one position on a smooth surface get bit-identical normals, seam or
 * not; (5) a welded vertex whose corners got different normals (a hard edge) is split into one vertex per normal.
 */
import { boundsDiagonal, positionBounds } from './positionBounds';
import { TripleTable } from './TripleTable';

/** Result of computeCreasedNormals: an index over new vertices, each new vertex's source vertex and its normal. */
export interface CreasedNormals {
  /** Three entries per kept (non-degenerate) triangle, into the new vertices. */
  index: Uint32Array;
  /** For each new vertex, the input vertex whose position, uv and colour it takes. */
  source: Uint32Array;
  /** Unit normal of each new vertex, three floats each. */
  normals: Float32Array;
  /** True when no two new vertices share a source vertex (the input's attributes can be reused as they are). */
  sourceIsInjective: boolean;
}

/** Computes crease-aware, area-weighted normals; see the file header for the algorithm. Pure and synchronous. */
export function computeCreasedNormals(
  positions: Float32Array,
  uvs: Float32Array | null,
  index: ArrayLike<number> | null,
  creaseAngleDegrees: number,
  /** RGB per vertex, or null: vertices of different colours are never welded (a colour seam stays sharp). */
  colors: Float32Array | null = null,
): CreasedNormals {
  const vertexCount = Math.floor(positions.length / 3);
  const cornerCount = index ? index.length - (index.length % 3) : vertexCount - (vertexCount % 3);
  const triangleCount = cornerCount / 3;
  // Corner → vertex as one typed array, so the hot loops below index memory instead of calling a closure.
  const cornerVertices = new Uint32Array(cornerCount);
  for (let c = 0; c < cornerCount; c++) cornerVertices[c] = index ? (index[c] as number) : c;
  const cornerVertex = (c: number): number => cornerVertices[c] as number;

  // (1) position ids on a grid relative to the bounding box.
  const bounds = positionBounds(positions);
  const diagonal = boundsDiagonal(bounds);
  const minX = bounds[0] as number,
    minY = bounds[1] as number,
    minZ = bounds[2] as number;
  const cell = diagonal > 0 ? diagonal / (1 << 20) : 1;
  const inverseCell = 1 / cell;
  const positionIds = new Int32Array(vertexCount);
  const positionTable = new TripleTable(vertexCount);
  for (let v = 0; v < vertexCount; v++) {
    const v3 = 3 * v;
    positionIds[v] = positionTable.idOf(
      Math.round(((positions[v3] as number) - minX) * inverseCell),
      Math.round(((positions[v3 + 1] as number) - minY) * inverseCell),
      Math.round(((positions[v3 + 2] as number) - minZ) * inverseCell),
    );
  }
  const positionCount = positionTable.size;

  // (2) weld by (position id, exact uv bits).
  const weldIds = new Int32Array(vertexCount);
  const weldTable = new TripleTable(vertexCount);
  const uvBits = uvs ? new Int32Array(uvs.buffer, uvs.byteOffset, vertexCount * 2) : null;
  for (let v = 0; v < vertexCount; v++) {
    weldIds[v] = uvBits
      ? weldTable.idOf(positionIds[v] as number, uvBits[2 * v] as number, uvBits[2 * v + 1] as number)
      : (positionIds[v] as number);
  }
  let weldCount = uvBits ? weldTable.size : positionCount;
  if (colors) {
    // A second weld: (the weld id above, the colour's id), the colour compared by its bits like the uv.
    const colorBits = new Int32Array(colors.buffer, colors.byteOffset, vertexCount * 3);
    const colorTable = new TripleTable(vertexCount);
    const colorWeldTable = new TripleTable(vertexCount);
    for (let v = 0; v < vertexCount; v++) {
      const color = colorTable.idOf(
        colorBits[3 * v] as number,
        colorBits[3 * v + 1] as number,
        colorBits[3 * v + 2] as number,
      );
      weldIds[v] = colorWeldTable.idOf(weldIds[v] as number, color, 0);
    }
    weldCount = colorWeldTable.size;
  }

  // (3) face normals (length = twice the area), dropping degenerate triangles.
  const minCross = diagonal * diagonal * 1e-12;
  const faceNormals = new Float64Array(triangleCount * 3);
  const faceUnit = new Float64Array(triangleCount * 3);
  const kept = new Uint8Array(triangleCount);
  let keptCount = 0;
  for (let t = 0; t < triangleCount; t++) {
    const a = cornerVertex(3 * t),
      b = cornerVertex(3 * t + 1),
      c = cornerVertex(3 * t + 2);
    const pa = positionIds[a] as number,
      pb = positionIds[b] as number,
      pc = positionIds[c] as number;
    if (pa === pb || pb === pc || pa === pc) continue;
    const a3 = 3 * a,
      b3 = 3 * b,
      c3 = 3 * c;
    const ax = positions[a3] as number,
      ay = positions[a3 + 1] as number,
      az = positions[a3 + 2] as number;
    const e1x = (positions[b3] as number) - ax,
      e1y = (positions[b3 + 1] as number) - ay,
      e1z = (positions[b3 + 2] as number) - az;
    const e2x = (positions[c3] as number) - ax,
      e2y = (positions[c3 + 1] as number) - ay,
      e2z = (positions[c3 + 2] as number) - az;
    const nx = e1y * e2z - e1z * e2y,
      ny = e1z * e2x - e1x * e2z,
      nz = e1x * e2y - e1y * e2x;
    const length = Math.sqrt(nx * nx + ny * ny + nz * nz);
    if (!(length > minCross)) continue;
    const t3 = 3 * t;
    faceNormals[t3] = nx;
    faceNormals[t3 + 1] = ny;
    faceNormals[t3 + 2] = nz;
    faceUnit[t3] = nx / length;
    faceUnit[t3 + 1] = ny / length;
    faceUnit[t3 + 2] = nz / length;
    kept[t] = 1;
    keptCount++;
  }

  // Bucket the kept faces around each position id.
  const bucketStart = new Int32Array(positionCount + 1);
  for (let t = 0; t < triangleCount; t++) {
    if (kept[t] === 0) continue;
    for (let k = 0; k < 3; k++) {
      const p = (positionIds[cornerVertex(3 * t + k)] as number) + 1;
      bucketStart[p] = (bucketStart[p] as number) + 1;
    }
  }
  for (let p = 0; p < positionCount; p++)
    bucketStart[p + 1] = (bucketStart[p + 1] as number) + (bucketStart[p] as number);
  const bucketFaces = new Int32Array(keptCount * 3);
  const cursor = bucketStart.slice(0, positionCount);
  for (let t = 0; t < triangleCount; t++) {
    if (kept[t] === 0) continue;
    for (let k = 0; k < 3; k++) {
      const p = positionIds[cornerVertex(3 * t + k)] as number;
      const at = cursor[p] as number;
      bucketFaces[at] = t;
      cursor[p] = at + 1;
    }
  }

  // (4) + (5): corner normals, then one new vertex per distinct (welded vertex, normal).
  const creaseDot = creaseAngleDegrees >= 180 ? -Infinity : Math.cos((Math.max(0, creaseAngleDegrees) * Math.PI) / 180);
  // Fast path: where every pair of faces around a position is within the crease, every corner there sums all of
  // them (in bucket order, so bit-identical to the general loop): compute that sum once per position.
  const smoothNormals = new Float64Array(positionCount * 3);
  const isSmooth = new Uint8Array(positionCount);
  for (let p = 0; p < positionCount; p++) {
    const start = bucketStart[p] as number,
      end = bucketStart[p + 1] as number;
    let smooth = true;
    if (creaseDot > -Infinity) {
      for (let i = start; i < end && smooth; i++) {
        const i3 = 3 * (bucketFaces[i] as number);
        const ix = faceUnit[i3] as number,
          iy = faceUnit[i3 + 1] as number,
          iz = faceUnit[i3 + 2] as number;
        for (let j = i + 1; j < end; j++) {
          const j3 = 3 * (bucketFaces[j] as number);
          if (
            ix * (faceUnit[j3] as number) + iy * (faceUnit[j3 + 1] as number) + iz * (faceUnit[j3 + 2] as number) <
            creaseDot
          ) {
            smooth = false;
            break;
          }
        }
      }
    }
    if (!smooth) continue;
    let sx = 0,
      sy = 0,
      sz = 0;
    for (let b = start; b < end; b++) {
      const f3 = 3 * (bucketFaces[b] as number);
      sx += faceNormals[f3] as number;
      sy += faceNormals[f3 + 1] as number;
      sz += faceNormals[f3 + 2] as number;
    }
    isSmooth[p] = 1;
    smoothNormals[3 * p] = sx;
    smoothNormals[3 * p + 1] = sy;
    smoothNormals[3 * p + 2] = sz;
  }
  const outIndex = new Uint32Array(keptCount * 3);
  let source = new Uint32Array(Math.max(16, Math.min(vertexCount, keptCount * 3)));
  let normals = new Float32Array(source.length * 3);
  let next = new Int32Array(source.length); // next new vertex with the same weld id, or -1
  const head = new Int32Array(weldCount).fill(-1);
  const sourceUsed = new Uint8Array(vertexCount);
  let sourceIsInjective = true;
  let newCount = 0;
  let out = 0;
  for (let t = 0; t < triangleCount; t++) {
    if (kept[t] === 0) continue;
    const t3 = 3 * t;
    const ux = faceUnit[t3] as number,
      uy = faceUnit[t3 + 1] as number,
      uz = faceUnit[t3 + 2] as number;
    for (let k = 0; k < 3; k++) {
      const v = cornerVertex(t3 + k);
      const p = positionIds[v] as number;
      let sx = 0,
        sy = 0,
        sz = 0;
      if (isSmooth[p] === 1) {
        sx = smoothNormals[3 * p] as number;
        sy = smoothNormals[3 * p + 1] as number;
        sz = smoothNormals[3 * p + 2] as number;
      } else
        for (let b = bucketStart[p] as number, end = bucketStart[p + 1] as number; b < end; b++) {
          const f3 = 3 * (bucketFaces[b] as number);
          if (
            f3 === t3 ||
            ux * (faceUnit[f3] as number) + uy * (faceUnit[f3 + 1] as number) + uz * (faceUnit[f3 + 2] as number) >=
              creaseDot
          ) {
            sx += faceNormals[f3] as number;
            sy += faceNormals[f3 + 1] as number;
            sz += faceNormals[f3 + 2] as number;
          }
        }
      let length = Math.sqrt(sx * sx + sy * sy + sz * sz);
      if (!(length > 0)) {
        // Faces that cancel out (a sheet and its reverse with a 180° crease): fall back to this face's normal.
        sx = ux;
        sy = uy;
        sz = uz;
        length = 1;
      }
      const nx = Math.fround(sx / length),
        ny = Math.fround(sy / length),
        nz = Math.fround(sz / length);
      const w = weldIds[v] as number;
      let found = -1;
      for (let n = head[w] as number; n !== -1; n = next[n] as number) {
        const n3 = 3 * n;
        if (normals[n3] === nx && normals[n3 + 1] === ny && normals[n3 + 2] === nz) {
          found = n;
          break;
        }
      }
      if (found === -1) {
        if (newCount === source.length) {
          const grownSource = new Uint32Array(source.length * 2);
          grownSource.set(source);
          source = grownSource;
          const grownNormals = new Float32Array(source.length * 3);
          grownNormals.set(normals);
          normals = grownNormals;
          const grownNext = new Int32Array(source.length);
          grownNext.set(next);
          next = grownNext;
        }
        found = newCount++;
        source[found] = v;
        if (sourceUsed[v] === 1) sourceIsInjective = false;
        sourceUsed[v] = 1;
        normals[3 * found] = nx;
        normals[3 * found + 1] = ny;
        normals[3 * found + 2] = nz;
        next[found] = head[w] as number;
        head[w] = found;
      }
      outIndex[out++] = found;
    }
  }
  return {
    index: outIndex,
    source: source.slice(0, newCount),
    normals: normals.slice(0, newCount * 3),
    sourceIsInjective,
  };
}
