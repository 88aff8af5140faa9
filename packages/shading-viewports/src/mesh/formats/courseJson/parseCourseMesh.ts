import type * as THREE from 'three';
import { MeshError } from '../../MeshError';
import { buildGeometry, type BuildGeometryOptions, type RawMesh } from '../../build/buildGeometry';
import { checkTriangleCount } from '../../build/checkTriangleCount';
import { colorsInUnitRange } from '../../build/colorsInUnitRange';
import { COURSE_KEYS } from './courseKeys';

export { COURSE_KEYS } from './courseKeys';

/**
 * The course's JSON mesh: flat number arrays; normals, texture coordinates and indices are optional. Other names
 * that course files use for the same arrays are read too (COURSE_KEYS; one name per array).
 */
export interface CourseMesh {
  /** x, y, z of each vertex. */
  vertexPositions: number[];
  /** x, y, z of each vertex's normal, one per vertex; computed when absent. */
  vertexNormals?: number[];
  /** u, v of each vertex (also read as `vertexTextureCoordinates`, `vertexTexCoords` or `texture_coords`). */
  vertexTextureCoords?: number[];
  /** Three vertex numbers per triangle (also read as `vertexIndices` or `triangleIndices`); when absent the positions are a triangle list. */
  indices?: number[];
  /**
   * Red, green, blue (3 numbers) or red, green, blue, alpha (4) of each vertex, from 0 to 1, or whole numbers from 0
   * to 255 throughout (divided by 255); alpha is dropped. Drawn by `mode="colors"`.
   */
  vertexColors?: number[];
  /** Another name of `indices` (one of the two). */
  vertexIndices?: number[];
  /** Another name of `indices` (one of the two). */
  triangleIndices?: number[];
  /** Another name of `vertexTextureCoords`. */
  vertexTextureCoordinates?: number[];
  /** Another name of `vertexTextureCoords`. */
  vertexTexCoords?: number[];
  /** Another name of `vertexTextureCoords`. */
  texture_coords?: number[];
}

/** Key names of arrays that are whole numbers by nature and are not an index (colours as bytes, material numbers, …). */
const NOT_AN_INDEX = /colou?r|normal|tex|uv|tangent|weight|joint|skin|material|group|bone|label|id$/i;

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
    throw new MeshError(
      'MESH_FORMAT',
      `A course mesh must be a JSON object with a "vertexPositions" array, but got ${describe(data)}.`,
    );
  }
  // Own properties only: a "__proto__" key or a polluted Object.prototype must not supply mesh data.
  const positions = ownField(data, 'vertexPositions');
  if (positions === undefined) {
    throw new MeshError(
      'MESH_FORMAT',
      'A course mesh needs a "vertexPositions" array (x, y, z per vertex); this object has none.',
    );
  }
  const [normalsKey, normals] = aliased(data, COURSE_KEYS.normals);
  const [uvsKey, uvs] = aliased(data, COURSE_KEYS.uvs);
  const [indicesKey, indices] = aliased(data, COURSE_KEYS.indices);
  const [colorsKey, colors] = aliased(data, COURSE_KEYS.colors);
  if (indices === undefined || indices === null) rejectUnknownIndex(data);

  const positionList = numberList(positions, 'vertexPositions');
  if (positionList.length === 0)
    throw new MeshError('MESH_EMPTY', '"vertexPositions" is empty; the mesh has no vertices.');
  if (positionList.length % 3 !== 0) {
    throw new MeshError(
      'MESH_LENGTH',
      `"vertexPositions" has ${positionList.length} numbers, which is not a multiple of 3 (x, y, z per vertex).`,
    );
  }
  const vertexCount = positionList.length / 3;
  const normalList = normals === undefined || normals === null ? null : numberList(normals, normalsKey);
  if (normalList && normalList.length !== positionList.length) {
    throw new MeshError(
      'MESH_LENGTH',
      `"${normalsKey}" has ${normalList.length} numbers but "vertexPositions" has ${positionList.length}; give one normal (3 numbers) per vertex, or leave "${normalsKey}" out.`,
    );
  }
  const uvList = uvs === undefined || uvs === null ? null : numberList(uvs, uvsKey);
  if (uvList && uvList.length !== vertexCount * 2) {
    throw new MeshError(
      'MESH_LENGTH',
      `"${uvsKey}" has ${uvList.length} numbers for ${vertexCount} vertices; give 2 per vertex (${vertexCount * 2}), or leave it out.`,
    );
  }
  const colorList = colors === undefined || colors === null ? null : numberList(colors, colorsKey);
  if (colorList && colorList.length !== vertexCount * 3 && colorList.length !== vertexCount * 4) {
    throw new MeshError(
      'MESH_LENGTH',
      `"${colorsKey}" has ${colorList.length} numbers for ${vertexCount} vertices; give 3 per vertex (red, green, blue: ${vertexCount * 3}) or 4 (with alpha: ${vertexCount * 4}), or leave it out.`,
    );
  }
  const indexList = indices === undefined || indices === null ? null : numberList(indices, indicesKey);
  if (indexList && indexList.length % 3 !== 0) {
    throw new MeshError(
      'MESH_LENGTH',
      `"${indicesKey}" has ${indexList.length} entries, which is not a multiple of 3 (three vertex numbers per triangle).`,
    );
  }
  if (!indexList && vertexCount % 3 !== 0) {
    throw new MeshError(
      'MESH_LENGTH',
      `Without "indices" the positions are a triangle list, but ${vertexCount} vertices is not a multiple of 3.`,
    );
  }
  if (indexList && indexList.length === 0)
    throw new MeshError('MESH_EMPTY', `"${indicesKey}" is empty; the mesh has no triangles.`);
  // Before any allocation proportional to the mesh.
  checkTriangleCount(indexList ? indexList.length / 3 : vertexCount / 3, options.maxTriangles, 'The course mesh');

  const positionArray = toFloat32(positionList, 'vertexPositions');
  const normalArray = normalList ? toFloat32(normalList, normalsKey) : null;
  const uvArray = uvList ? toFloat32(uvList, uvsKey) : null;
  const colorArray = colorList
    ? colorsInUnitRange(
        toFloat32(colorList, colorsKey),
        colorList.length === vertexCount * 3 ? 3 : 4,
        'The course mesh',
        (i) => `${colorsKey}[${i}]`,
      )
    : null;
  let indexArray: Uint16Array | Uint32Array | null = null;
  if (indexList) {
    // The type the geometry keeps (Uint16 below 65535 vertices), so buildGeometry filters it in place without a copy.
    indexArray = vertexCount <= 65535 ? new Uint16Array(indexList.length) : new Uint32Array(indexList.length);
    for (let i = 0; i < indexList.length; i++) {
      const k = indexList[i];
      if (typeof k !== 'number' || !Number.isFinite(k)) {
        throw new MeshError(
          'MESH_NAN',
          `${indicesKey}[${i}] is ${describe(k)}; every index must be a whole number from 0 to ${vertexCount - 1}.`,
        );
      }
      if (!Number.isInteger(k) || k < 0 || k >= vertexCount) {
        throw new MeshError(
          'MESH_INDEX_RANGE',
          `${indicesKey}[${i}] = ${k} but the mesh has ${vertexCount} vertices; every index must be a whole number from 0 to ${vertexCount - 1}.`,
        );
      }
      indexArray[i] = k;
    }
  }
  return {
    positions: positionArray,
    normals: normalArray,
    uvs: uvArray,
    colors: colorArray,
    index: indexArray,
    label: 'The course mesh',
    checked: true,
  };
}

/** The one key of `keys` the object has (the first name when it has none) and its value; MESH_FORMAT for two. */
function aliased(object: object, keys: readonly string[]): [string, unknown] {
  const present = keys.filter((key) => ownField(object, key) !== undefined);
  if (present.length > 1) {
    throw new MeshError(
      'MESH_FORMAT',
      `${present.map((k) => `"${k}"`).join(' and ')} name the same array; a course mesh gives each array once, so keep one.`,
    );
  }
  const key = present[0] ?? (keys[0] as string);
  return [key, ownField(object, key)];
}

/**
 * A file without any index key whose unknown key holds whole numbers only is a mesh whose index has a name this
 * loader does not know: drawing its positions as a triangle list would show shards, so it is an error naming the key.
 */
function rejectUnknownIndex(object: object): void {
  const known: readonly string[] = Object.values(COURSE_KEYS).flat();
  for (const key of Object.keys(object)) {
    if (known.includes(key) || NOT_AN_INDEX.test(key)) continue;
    const value = (object as Record<string, unknown>)[key];
    if (!Array.isArray(value) && !(ArrayBuffer.isView(value) && !(value instanceof DataView))) continue;
    const list = value as ArrayLike<unknown>;
    if (list.length === 0) continue;
    let whole = true;
    for (let i = 0; i < list.length && whole; i++) {
      const v = list[i];
      whole = typeof v === 'number' && Number.isInteger(v) && v >= 0;
    }
    if (!whole) continue;
    throw new MeshError(
      'MESH_FORMAT',
      `"${key}" holds ${list.length.toLocaleString('en-US')} whole numbers, which look like triangle indices, but it is not a key this loader reads, and without indices the positions would be drawn as a triangle list; rename it to "indices" (also read: ${COURSE_KEYS.indices
        .slice(1)
        .map((k) => `"${k}"`)
        .join(', ')}).`,
    );
  }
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
      throw new MeshError(
        'MESH_NAN',
        `${field}[${i}] is ${v}; every entry must be a finite number that fits a 32-bit float.`,
      );
    }
  }
  return out;
}

function describe(value: unknown): string {
  if (value === null) return 'null';
  if (value === undefined) return 'missing (undefined or a hole in the array)';
  if (typeof value === 'string')
    return `the string ${JSON.stringify(value.length > 20 ? `${value.slice(0, 20)}…` : value)}`;
  if (typeof value === 'number') return String(value);
  if (Array.isArray(value)) return 'an array';
  return `a ${typeof value}`;
}
