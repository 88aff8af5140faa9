import type * as THREE from 'three';
import { PLYLoader } from 'three/examples/jsm/loaders/PLYLoader.js';
import { MeshError } from './MeshError';
import { buildGeometry, type BuildGeometryOptions } from './buildGeometry';
import { checkTriangleCount } from './checkTriangleCount';
import { rawMeshFromGeometry } from './rawMeshFromGeometry';

const LABEL = 'The PLY file';

const SIZES: Record<string, number> = {
  char: 1, int8: 1, uchar: 1, uint8: 1,
  short: 2, int16: 2, ushort: 2, uint16: 2,
  int: 4, int32: 4, uint: 4, uint32: 4, float: 4, float32: 4,
  double: 8, float64: 8,
};

interface PlyElement {
  name: string;
  count: number;
  /** Bytes of the fixed-size properties, plus the count field of each list. */
  minBytes: number;
  properties: string[];
}

/**
 * Reads ASCII or binary PLY with three's PLYLoader (triangles and quads; larger polygons are skipped by the loader).
 * The header is read first: vertex and face counts against maxTriangles, a point cloud (no faces) is MESH_EMPTY,
 * and a body shorter than the header promises is MESH_PARSE, before the loader allocates anything.
 */
export function parsePly(bytes: ArrayBuffer, options: BuildGeometryOptions = {}): THREE.BufferGeometry {
  const head = new TextDecoder('latin1').decode(new Uint8Array(bytes, 0, Math.min(bytes.byteLength, 65536)));
  const match = /^ply\r?\n([\s\S]*?)end_header[ \t]*(\r\n|\r|\n)/.exec(head);
  if (!match) throw new MeshError('MESH_PARSE', `${LABEL} has no complete header: it must start with "ply" and the header must end with "end_header".`);
  const headerLength = match[0].length;
  let format = '';
  const elements: PlyElement[] = [];
  for (const rawLine of (match[1] ?? '').split(/\r\n|\r|\n/)) {
    const words = rawLine.trim().split(/\s+/);
    const current = elements[elements.length - 1];
    if (words[0] === 'format') format = words[1] ?? '';
    else if (words[0] === 'element') {
      const count = Number(words[2]);
      if (!Number.isInteger(count) || count < 0) throw new MeshError('MESH_PARSE', `${LABEL}: "${rawLine.trim()}" needs a whole number of items.`);
      elements.push({ name: words[1] ?? '', count, minBytes: 0, properties: [] });
    } else if (words[0] === 'property') {
      if (!current) throw new MeshError('MESH_PARSE', `${LABEL}: "${rawLine.trim()}" comes before any "element" line.`);
      const isList = words[1] === 'list';
      const type = isList ? words[2] : words[1];
      const size = type === undefined ? undefined : SIZES[type];
      const itemSize = isList && words[3] !== undefined ? SIZES[words[3]] : 0;
      if (size === undefined || itemSize === undefined) throw new MeshError('MESH_PARSE', `${LABEL}: unknown property type in "${rawLine.trim()}".`);
      const name = (isList ? words[4] : words[2]) ?? '';
      current.properties.push(name);
      // A face list holds at least 3 indices; other lists may be empty.
      current.minBytes += size + (isList && current.name === 'face' ? 3 * itemSize : 0);
    }
  }
  if (format !== 'ascii' && format !== 'binary_little_endian' && format !== 'binary_big_endian') {
    throw new MeshError('MESH_PARSE', `${LABEL}: format "${format}" is not ascii, binary_little_endian or binary_big_endian.`);
  }
  const vertex = elements.find((e) => e.name === 'vertex');
  const face = elements.find((e) => e.name === 'face');
  if (!vertex || !['x', 'y', 'z'].every((p) => vertex.properties.includes(p))) {
    throw new MeshError('MESH_PARSE', `${LABEL} has no "element vertex" with x, y and z properties.`);
  }
  checkTriangleCount(face?.count ?? 0, options.maxTriangles, LABEL);
  if (vertex.count > 3 * (options.maxTriangles ?? 5_000_000)) {
    throw new MeshError('MESH_TOO_LARGE', `${LABEL} has ${vertex.count.toLocaleString('en-US')} vertices, more than three per allowed triangle (maxTriangles = ${(options.maxTriangles ?? 5_000_000).toLocaleString('en-US')}).`);
  }
  if (!face || face.count === 0) throw new MeshError('MESH_EMPTY', `${LABEL} has no faces (a point cloud?); only triangle meshes can be shaded.`);
  if (!face.properties.includes('vertex_indices') && !face.properties.includes('vertex_index')) {
    throw new MeshError('MESH_PARSE', `${LABEL}: "element face" has no "vertex_indices" list.`);
  }
  const bodyBytes = bytes.byteLength - headerLength;
  if (format === 'ascii') {
    const body = new TextDecoder('latin1').decode(new Uint8Array(bytes, headerLength));
    const lines = body.split(/\r\n|\r|\n/).filter((l) => l.trim() !== '').length;
    const expected = elements.reduce((sum, e) => sum + e.count, 0);
    if (lines < expected) throw new MeshError('MESH_PARSE', `${LABEL} is truncated: the header promises ${expected} data lines but only ${lines} follow.`);
  } else {
    const expected = elements.reduce((sum, e) => sum + e.count * e.minBytes, 0);
    if (bodyBytes < expected) {
      throw new MeshError('MESH_PARSE', `${LABEL} is truncated: the header promises at least ${expected.toLocaleString('en-US')} bytes of data but only ${bodyBytes.toLocaleString('en-US')} follow.`);
    }
  }
  let geometry: THREE.BufferGeometry;
  try {
    geometry = new PLYLoader().parse(bytes);
  } catch (error) {
    throw new MeshError('MESH_PARSE', `${LABEL} could not be read: ${error instanceof Error ? error.message : String(error)}.`, { cause: error });
  }
  try {
    if (!geometry.getIndex()) throw new MeshError('MESH_EMPTY', `${LABEL} has no triangles or quads.`);
    return buildGeometry(rawMeshFromGeometry(geometry, LABEL), options);
  } finally {
    geometry.dispose();
  }
}
