import * as THREE from 'three';
import { MeshError } from '../../MeshError';
import { buildGeometry, type BuildGeometryOptions } from '../../build/buildGeometry';
import { checkTriangleCount } from '../../build/checkTriangleCount';
import { rawMeshFromGeometry } from '../../build/rawMeshFromGeometry';
import { field } from '../jsonFields';

const LABEL = 'The three.js JSON geometry';

/**
 * Reads three's own geometry JSON (`BufferGeometry.toJSON()`, `{"type":"BufferGeometry","data":{"attributes":…}}`)
 * with BufferGeometryLoader. Only position, normal, uv, color and the index are handed to the loader, after checking
 * their arrays hold numbers (a typed array would silently read null as 0) and the triangle count.
 */
export function parseThreeJson(json: unknown, options: BuildGeometryOptions = {}): THREE.BufferGeometry {
  const data = field(json, 'data');
  const attributes = field(data, 'attributes');
  const position = field(attributes, 'position');
  if (position === undefined) {
    const type = field(json, 'type');
    if (typeof type === 'string' && type !== 'BufferGeometry' && data === undefined) {
      throw new MeshError(
        'MESH_FORMAT',
        `${LABEL} describes a parametric ${type} (its parameters, not its vertices); save the vertices instead: new THREE.BufferGeometry().copy(geometry).toJSON().`,
      );
    }
    throw new MeshError('MESH_FORMAT', `${LABEL} needs data.attributes.position; this JSON has none.`);
  }
  const index = field(data, 'index');
  const positionArray = field(position, 'array');
  const indexArray = field(index, 'array');
  const positionLength = lengthOf(positionArray, 'data.attributes.position.array');
  const triangles = indexArray !== undefined ? lengthOf(indexArray, 'data.index.array') / 3 : positionLength / 9;
  checkTriangleCount(Math.floor(triangles), options.maxTriangles, LABEL);

  const picked: Record<string, unknown> = { position };
  for (const name of ['normal', 'uv', 'color']) {
    const attribute = field(attributes, name);
    if (attribute !== undefined) picked[name] = attribute;
  }
  for (const [name, attribute] of Object.entries(picked))
    checkNumbers(field(attribute, 'array'), `data.attributes.${name}.array`);
  if (index !== undefined) checkNumbers(indexArray, 'data.index.array');

  const sanitized: Record<string, unknown> = {
    data: {
      attributes: picked,
      ...(index !== undefined ? { index } : {}),
      ...(field(data, 'interleavedBuffers') !== undefined
        ? { interleavedBuffers: field(data, 'interleavedBuffers') }
        : {}),
      ...(field(data, 'arrayBuffers') !== undefined ? { arrayBuffers: field(data, 'arrayBuffers') } : {}),
    },
  };
  let geometry: THREE.BufferGeometry;
  try {
    geometry = new THREE.BufferGeometryLoader().parse(sanitized);
  } catch (error) {
    throw new MeshError(
      'MESH_PARSE',
      `${LABEL} could not be read: ${error instanceof Error ? error.message : String(error)}.`,
      { cause: error },
    );
  }
  try {
    return buildGeometry(rawMeshFromGeometry(geometry, LABEL), options);
  } finally {
    geometry.dispose();
  }
}

function lengthOf(array: unknown, name: string): number {
  if (Array.isArray(array)) return array.length;
  if (array === undefined) return 0; // interleaved attributes keep their numbers elsewhere
  throw new MeshError('MESH_FORMAT', `${LABEL}: ${name} must be an array of numbers.`);
}

function checkNumbers(array: unknown, name: string): void {
  if (!Array.isArray(array)) return;
  for (let i = 0; i < array.length; i++) {
    const v: unknown = array[i];
    if (typeof v !== 'number' || !Number.isFinite(v)) {
      throw new MeshError(
        'MESH_NAN',
        `${LABEL}: ${name}[${i}] is ${v === undefined ? 'missing' : JSON.stringify(v)}; every entry must be a finite number.`,
      );
    }
  }
}
