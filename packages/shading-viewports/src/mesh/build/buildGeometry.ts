import * as THREE from 'three';
import { MeshError } from '../MeshError';
import { computeCreasedNormals, type CreasedNormals } from './computeCreasedNormals';
import { checkTriangleCount } from './checkTriangleCount';
import { boundsDiagonal, positionBounds } from './positionBounds';

/** Flat arrays of one triangle mesh, as a parser produced them; buildGeometry validates and owns them. */
export interface RawMesh {
  /** Three floats per vertex. */
  positions: Float32Array;
  /** Three floats per vertex, given by the file; null when the file has none (or they must not be trusted). */
  normals?: Float32Array | null;
  /** Two floats per vertex, or null. */
  uvs?: Float32Array | null;
  /** Red, green, blue per vertex (three floats, 0–1, as the canvas shows them), or null: the `color` attribute. */
  colors?: Float32Array | null;
  /** Three vertex numbers per triangle; null means the positions are a triangle list. */
  index?: ArrayLike<number> | null;
  /** How messages name the file, e.g. "the OBJ file" or "vertexPositions". */
  label: string;
  /**
   * Set by a reader that has already checked every number is finite and every index is a vertex, and that hands its
   * arrays over: buildGeometry then skips those checks and may rewrite the index in place.
   */
  checked?: boolean;
}

/** Options of buildGeometry (the subset of LoadMeshOptions that shapes the geometry). */
export interface BuildGeometryOptions {
  /** Degrees between two faces above which their shared edge stays hard, default 60. */
  creaseAngle?: number;
  /** Recompute normals even when the file has them, default false. */
  recomputeNormals?: boolean;
  /** Reject meshes with more triangles, default 5 000 000. */
  maxTriangles?: number;
  /** A file without faces becomes a point cloud (for points mode) instead of MESH_EMPTY, default false. */
  allowPoints?: boolean;
}

/**
 * Turns validated-or-not flat arrays into the geometry loadMesh promises: position + normal (+ uv, + color), Float32,
 * indexed, triangles only, degenerate triangles dropped, normals computed when missing (vertices of different colours
 * are not welded, so colour seams stay). Throws MeshError.
 */
export function buildGeometry(
  raw: RawMesh,
  options: BuildGeometryOptions = {},
  /** Receives the computed normals (when they are computed), so a caller can reuse them without a second pass. */
  onCreased?: (creased: CreasedNormals) => void,
): THREE.BufferGeometry {
  const { positions, label } = raw;
  const normals = raw.normals ?? null;
  const uvs = raw.uvs ?? null;
  const colors = raw.colors ?? null;
  const index = raw.index ?? null;

  if (positions.length % 3 !== 0) {
    throw new MeshError(
      'MESH_LENGTH',
      `${label}: the positions have ${positions.length} numbers, which is not a multiple of 3 (x, y, z per vertex).`,
    );
  }
  const vertexCount = positions.length / 3;
  if (vertexCount === 0) throw new MeshError('MESH_EMPTY', `${label} has no vertices.`);
  if (normals && normals.length !== positions.length) {
    throw new MeshError(
      'MESH_LENGTH',
      `${label}: there are ${normals.length / 3} normals for ${vertexCount} vertices; give one normal (3 numbers) per vertex, or none.`,
    );
  }
  if (uvs && uvs.length !== vertexCount * 2) {
    throw new MeshError(
      'MESH_LENGTH',
      `${label}: there are ${uvs.length} texture coordinates for ${vertexCount} vertices; give 2 per vertex, or none.`,
    );
  }
  if (colors && colors.length !== positions.length) {
    throw new MeshError(
      'MESH_LENGTH',
      `${label}: there are ${colors.length / 3} colours for ${vertexCount} vertices; give one colour (red, green, blue) per vertex, or none.`,
    );
  }
  if (index && index.length % 3 !== 0) {
    throw new MeshError(
      'MESH_LENGTH',
      `${label}: the index has ${index.length} entries, which is not a multiple of 3 (three vertices per triangle).`,
    );
  }
  if (!index && vertexCount % 3 !== 0) {
    throw new MeshError(
      'MESH_LENGTH',
      `${label}: without an index the vertices are a triangle list, but ${vertexCount} vertices is not a multiple of 3.`,
    );
  }
  const triangleCount = index ? index.length / 3 : vertexCount / 3;
  checkTriangleCount(triangleCount, options.maxTriangles, label);
  if (triangleCount === 0) throw new MeshError('MESH_EMPTY', `${label} has no triangles.`);

  if (!raw.checked) assertChecked(positions, normals, uvs, index, vertexCount, label);
  if (colors && !raw.checked) assertFinite(colors, 3, label, 'colour');

  const geometry = new THREE.BufferGeometry();
  if (normals && !options.recomputeNormals) {
    // An index handed over is filtered in place; the user's own arrays are only read.
    const into =
      raw.checked && isIndexArray(index)
        ? index
        : vertexCount <= 65535
          ? new Uint16Array(triangleCount * 3)
          : new Uint32Array(triangleCount * 3);
    const kept = keptTriangles(positions, index, triangleCount, into);
    if (kept.length === 0) throw emptyError(label);
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geometry.setAttribute('normal', new THREE.BufferAttribute(normals, 3));
    if (uvs) geometry.setAttribute('uv', new THREE.BufferAttribute(uvs, 2));
    if (colors) geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    if (index || kept.length !== triangleCount * 3) geometry.setIndex(indexAttribute(kept, vertexCount));
    return geometry;
  }

  const result = computeCreasedNormals(positions, uvs, index, options.creaseAngle ?? 60, colors);
  if (result.index.length === 0) throw emptyError(label);
  onCreased?.(result);
  const { source } = result;
  const outPositions = new Float32Array(source.length * 3);
  const outUvs = uvs ? new Float32Array(source.length * 2) : null;
  const outColors = colors ? new Float32Array(source.length * 3) : null;
  for (let n = 0; n < source.length; n++) {
    const s = source[n] as number;
    outPositions[3 * n] = positions[3 * s] as number;
    outPositions[3 * n + 1] = positions[3 * s + 1] as number;
    outPositions[3 * n + 2] = positions[3 * s + 2] as number;
    if (outUvs && uvs) {
      outUvs[2 * n] = uvs[2 * s] as number;
      outUvs[2 * n + 1] = uvs[2 * s + 1] as number;
    }
    if (outColors && colors) {
      outColors[3 * n] = colors[3 * s] as number;
      outColors[3 * n + 1] = colors[3 * s + 1] as number;
      outColors[3 * n + 2] = colors[3 * s + 2] as number;
    }
  }
  geometry.setAttribute('position', new THREE.BufferAttribute(outPositions, 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(result.normals, 3));
  if (outUvs) geometry.setAttribute('uv', new THREE.BufferAttribute(outUvs, 2));
  if (outColors) geometry.setAttribute('color', new THREE.BufferAttribute(outColors, 3));
  geometry.setIndex(indexAttribute(result.index, source.length));
  return geometry;
}

/** Every number finite and every index a vertex of the mesh, else MeshError. */
function assertChecked(
  positions: Float32Array,
  normals: Float32Array | null,
  uvs: Float32Array | null,
  index: ArrayLike<number> | null,
  vertexCount: number,
  label: string,
): void {
  assertFinite(positions, 3, label, 'position');
  if (normals) assertFinite(normals, 3, label, 'normal');
  if (uvs) assertFinite(uvs, 2, label, 'texture coordinate');
  if (index && !(isIndexArray(index) && largest(index) < vertexCount)) {
    for (let i = 0; i < index.length; i++) {
      const k = index[i] as number;
      if (!Number.isInteger(k) || k < 0 || k >= vertexCount) {
        throw new MeshError(
          'MESH_INDEX_RANGE',
          `${label}: index ${i} is ${k} but the mesh has ${vertexCount} vertices (valid: integers 0 to ${vertexCount - 1}).`,
        );
      }
    }
  }
}

function emptyError(label: string): MeshError {
  return new MeshError(
    'MESH_EMPTY',
    `${label} has no triangle with a non-zero area; every triangle has two corners at the same place or all three on a line.`,
  );
}

function assertFinite(values: Float32Array, itemSize: number, label: string, what: string): void {
  // x * 0 is 0 for every finite x and NaN for NaN and ±Infinity: one multiply-add per number says whether to look.
  let probe = 0;
  for (let i = 0; i < values.length; i++) probe += (values[i] as number) * 0;
  if (probe === 0) return;
  for (let i = 0; i < values.length; i++) {
    if (!Number.isFinite(values[i])) {
      throw new MeshError(
        'MESH_NAN',
        `${label}: ${what} ${Math.floor(i / itemSize)} has a component that is ${values[i]}; every number must be finite.`,
      );
    }
  }
}

/** The largest entry of an integer index (whose entries are whole and not negative by their type). */
function largest(index: Uint16Array | Uint32Array): number {
  let max = 0;
  for (let i = 0; i < index.length; i++) if ((index[i] as number) > max) max = index[i] as number;
  return max;
}

function isIndexArray(index: ArrayLike<number> | null): index is Uint16Array | Uint32Array {
  return index instanceof Uint16Array || index instanceof Uint32Array;
}

/**
 * The corners of the triangles whose area is not (nearly) zero, written into `kept` from its start (which may be
 * `index` itself: a triangle is read before anything is written over it) and returned as a view of it.
 */
function keptTriangles<T extends Uint16Array | Uint32Array>(
  positions: Float32Array,
  index: ArrayLike<number> | null,
  triangleCount: number,
  kept: T,
): T {
  const diagonal = boundsDiagonal(positionBounds(positions));
  const minCross = diagonal * diagonal * 1e-12;
  let out = 0;
  for (let t = 0; t < triangleCount; t++) {
    const a = index ? (index[3 * t] as number) : 3 * t;
    const b = index ? (index[3 * t + 1] as number) : 3 * t + 1;
    const c = index ? (index[3 * t + 2] as number) : 3 * t + 2;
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
    if (!(Math.sqrt(nx * nx + ny * ny + nz * nz) > minCross)) continue;
    kept[out++] = a;
    kept[out++] = b;
    kept[out++] = c;
  }
  return kept.subarray(0, out) as T;
}

/** Uint16 when every index fits below 65535 (WebGL2 always treats 65535 as primitive restart), else Uint32. */
function indexAttribute(indices: Uint16Array | Uint32Array, vertexCount: number): THREE.BufferAttribute {
  if (indices instanceof Uint16Array) return new THREE.BufferAttribute(indices, 1);
  if (vertexCount <= 65535) return new THREE.BufferAttribute(Uint16Array.from(indices), 1);
  return new THREE.BufferAttribute(indices.length === indices.buffer.byteLength / 4 ? indices : indices.slice(), 1);
}
