import type * as THREE from 'three';
import { MeshError } from './MeshError';
import { buildGeometry, type BuildGeometryOptions, type RawMesh } from './buildGeometry';
import { checkTriangleCount } from './checkTriangleCount';

/** The course's JSON mesh: flat number arrays; normals, texture coordinates and indices are optional. */
export interface CourseMesh {
  /** x, y, z of each vertex. */
  vertexPositions: number[];
  /** x, y, z of each vertex's normal, one per vertex; computed when absent. */
  vertexNormals?: number[];
  /** u, v of each vertex. */
  vertexTextureCoords?: number[];
  /** Three vertex numbers per triangle; when absent the positions are a triangle list. */
  indices?: number[];
}

/**
 * Validates a parsed course JSON mesh (the object, not the text) and builds its geometry. Synchronous and pure
 * (no DOM, no three loaders). Throws MeshError; never reads a bad entry as 0.
 */
export function parseCourseMesh(data: unknown, options: BuildGeometryOptions = {}): THREE.BufferGeometry {
  return buildGeometry(readCourseMesh(data, options), options);
}

/**
 * The validating half of parseCourseMesh: checks every field and converts it to typed arrays, without three, so the
 * course-JSON worker can run it and hand the arrays over. Throws MeshError.
 */
export function readCourseMesh(data: unknown, options: Pick<BuildGeometryOptions, 'maxTriangles'> = {}): RawMesh {
  if (typeof data !== 'object' || data === null || Array.isArray(data)) {
    throw new MeshError('MESH_FORMAT', `A course mesh must be a JSON object with a "vertexPositions" array, but got ${describe(data)}.`);
  }
  // Own properties only: a "__proto__" key or a polluted Object.prototype must not supply mesh data.
  const positions = ownField(data, 'vertexPositions');
  if (positions === undefined) {
    throw new MeshError('MESH_FORMAT', 'A course mesh needs a "vertexPositions" array (x, y, z per vertex); this object has none.');
  }
  const normals = ownField(data, 'vertexNormals');
  const uvs = ownField(data, 'vertexTextureCoords');
  const indices = ownField(data, 'indices');

  const positionList = numberList(positions, 'vertexPositions');
  if (positionList.length === 0) throw new MeshError('MESH_EMPTY', '"vertexPositions" is empty; the mesh has no vertices.');
  if (positionList.length % 3 !== 0) {
    throw new MeshError('MESH_LENGTH', `"vertexPositions" has ${positionList.length} numbers, which is not a multiple of 3 (x, y, z per vertex).`);
  }
  const vertexCount = positionList.length / 3;
  const normalList = normals === undefined || normals === null ? null : numberList(normals, 'vertexNormals');
  if (normalList && normalList.length !== positionList.length) {
    throw new MeshError('MESH_LENGTH', `"vertexNormals" has ${normalList.length} numbers but "vertexPositions" has ${positionList.length}; give one normal (3 numbers) per vertex, or leave "vertexNormals" out.`);
  }
  const uvList = uvs === undefined || uvs === null ? null : numberList(uvs, 'vertexTextureCoords');
  if (uvList && uvList.length !== vertexCount * 2) {
    throw new MeshError('MESH_LENGTH', `"vertexTextureCoords" has ${uvList.length} numbers for ${vertexCount} vertices; give 2 per vertex (${vertexCount * 2}), or leave it out.`);
  }
  const indexList = indices === undefined || indices === null ? null : numberList(indices, 'indices');
  if (indexList && indexList.length % 3 !== 0) {
    throw new MeshError('MESH_LENGTH', `"indices" has ${indexList.length} entries, which is not a multiple of 3 (three vertex numbers per triangle).`);
  }
  if (!indexList && vertexCount % 3 !== 0) {
    throw new MeshError('MESH_LENGTH', `Without "indices" the positions are a triangle list, but ${vertexCount} vertices is not a multiple of 3.`);
  }
  if (indexList && indexList.length === 0) throw new MeshError('MESH_EMPTY', '"indices" is empty; the mesh has no triangles.');
  // Before any allocation proportional to the mesh.
  checkTriangleCount(indexList ? indexList.length / 3 : vertexCount / 3, options.maxTriangles, 'The course mesh');

  const positionArray = toFloat32(positionList, 'vertexPositions');
  const normalArray = normalList ? toFloat32(normalList, 'vertexNormals') : null;
  const uvArray = uvList ? toFloat32(uvList, 'vertexTextureCoords') : null;
  let indexArray: Uint16Array | Uint32Array | null = null;
  if (indexList) {
    // The type the geometry keeps (Uint16 below 65535 vertices), so buildGeometry filters it in place without a copy.
    indexArray = vertexCount <= 65535 ? new Uint16Array(indexList.length) : new Uint32Array(indexList.length);
    for (let i = 0; i < indexList.length; i++) {
      const k = indexList[i];
      if (typeof k !== 'number' || !Number.isFinite(k)) {
        throw new MeshError('MESH_NAN', `indices[${i}] is ${describe(k)}; every index must be a whole number from 0 to ${vertexCount - 1}.`);
      }
      if (!Number.isInteger(k) || k < 0 || k >= vertexCount) {
        throw new MeshError('MESH_INDEX_RANGE', `indices[${i}] = ${k} but the mesh has ${vertexCount} vertices; every index must be a whole number from 0 to ${vertexCount - 1}.`);
      }
      indexArray[i] = k;
    }
  }
  return { positions: positionArray, normals: normalArray, uvs: uvArray, index: indexArray, label: 'The course mesh', checked: true };
}

function ownField(object: object, key: string): unknown {
  return Object.prototype.hasOwnProperty.call(object, key) ? (object as Record<string, unknown>)[key] : undefined;
}

/** A plain array or a typed array (not a DataView), else MESH_FORMAT. */
function numberList(value: unknown, field: string): ArrayLike<unknown> {
  if (Array.isArray(value)) return value;
  if (ArrayBuffer.isView(value) && !(value instanceof DataView)) return value as unknown as ArrayLike<number>;
  throw new MeshError('MESH_FORMAT', `"${field}" must be an array of numbers, but it is ${describe(value)}.`);
}

/** One pass: type check, float32 conversion, finiteness check of the converted value (1e39 overflows float32). */
function toFloat32(list: ArrayLike<unknown>, field: string): Float32Array {
  const out = new Float32Array(list.length);
  for (let i = 0; i < list.length; i++) {
    const v = list[i];
    if (typeof v !== 'number') {
      throw new MeshError('MESH_NAN', `${field}[${i}] is ${describe(v)}; every entry must be a finite number.`);
    }
    out[i] = v;
    if (!Number.isFinite(out[i])) {
      throw new MeshError('MESH_NAN', `${field}[${i}] is ${v}; every entry must be a finite number that fits a 32-bit float.`);
    }
  }
  return out;
}

function describe(value: unknown): string {
  if (value === null) return 'null';
  if (value === undefined) return 'missing (undefined or a hole in the array)';
  if (typeof value === 'string') return `the string ${JSON.stringify(value.length > 20 ? `${value.slice(0, 20)}…` : value)}`;
  if (typeof value === 'number') return String(value);
  if (Array.isArray(value)) return 'an array';
  return `a ${typeof value}`;
}
