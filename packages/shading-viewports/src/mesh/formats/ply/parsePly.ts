import type * as THREE from 'three';
import { PLYLoader } from 'three/examples/jsm/loaders/PLYLoader.js';
import { MeshError } from '../../MeshError';
import { buildGeometry, type BuildGeometryOptions } from '../../build/buildGeometry';
import { DEFAULT_MAX_TRIANGLES, checkTriangleCount } from '../../build/checkTriangleCount';
import { buildPointCloud, pointCloudError } from '../../modes/pointCloud';
import { rawMeshFromGeometry } from '../../build/rawMeshFromGeometry';
import { withFileColors } from '../withFileColors';
import { AsciiBody, BinaryBody, LABEL, SIZES, concat, type PlyElement } from './plyBody';

/**
 * Reads ASCII or binary PLY: triangles, quads and larger polygons (fanned from their first corner), with any other
 * per-face properties (texture coordinates, colours, flags) and any other elements skipped by their declared types.
 * A file without faces is a point cloud: with `allowPoints` it becomes one (see buildPointCloud), else MESH_EMPTY says
 * to use points mode. The header is read first: face and vertex counts against maxTriangles, and a body shorter than
 * the header promises is MESH_PARSE, before anything large is allocated.
 *
 * The vertex element is read by three's PLYLoader (its property names, types and aliases), handed a file that holds
 * that element only. The faces are read here, because PLYLoader cannot keep them as the file gives them: it drops
 * polygons with more than four corners, and as soon as the faces carry texture coordinates or colours it returns a
 * triangle soup (three new vertices per face) instead of the file's shared vertices. Vertex colours (`red`, `green`,
 * `blue`, also `diffuse_red`…) become the `color` attribute as the file gives them (bytes divided by 255; floats as
 * they are; alpha dropped); per-face colours are not read.
 */
export function parsePly(bytes: ArrayBuffer, options: BuildGeometryOptions = {}): THREE.BufferGeometry {
  const head = new TextDecoder('latin1').decode(new Uint8Array(bytes, 0, Math.min(bytes.byteLength, 65536)));
  const match = /^ply\r?\n([\s\S]*?)end_header[ \t]*(\r\n|\r|\n)/.exec(head);
  if (!match)
    throw new MeshError(
      'MESH_PARSE',
      `${LABEL} has no complete header: it must start with "ply" and the header must end with "end_header".`,
    );
  const headerLength = match[0].length;
  let format = '';
  const elements: PlyElement[] = [];
  for (const rawLine of (match[1] ?? '').split(/\r\n|\r|\n/)) {
    const line = rawLine.trim();
    const words = line.split(/\s+/);
    const current = elements[elements.length - 1];
    if (words[0] === 'format') format = words[1] ?? '';
    else if (words[0] === 'element') {
      const count = Number(words[2]);
      if (!Number.isInteger(count) || count < 0)
        throw new MeshError('MESH_PARSE', `${LABEL}: "${line}" needs a whole number of items.`);
      elements.push({
        name: words[1] ?? '',
        count,
        minBytes: 0,
        properties: [],
        lines: [`element ${words[1] ?? ''} ${count}`],
      });
    } else if (words[0] === 'property') {
      if (!current) throw new MeshError('MESH_PARSE', `${LABEL}: "${line}" comes before any "element" line.`);
      const isList = words[1] === 'list';
      const type = isList ? words[3] : words[1];
      const countType = isList ? words[2] : undefined;
      const size = type === undefined ? undefined : SIZES[type];
      const countSize = countType === undefined ? 0 : SIZES[countType];
      if (size === undefined || countSize === undefined)
        throw new MeshError('MESH_PARSE', `${LABEL}: unknown property type in "${line}".`);
      current.properties.push({
        name: (isList ? words[4] : words[2]) ?? '',
        type: type as string,
        ...(countType ? { countType } : {}),
      });
      current.lines.push(words.join(' '));
      // Only the count of a list is certain: any list may be empty (a face of fewer than 3 corners is skipped).
      current.minBytes += isList ? countSize : size;
    }
  }
  if (format !== 'ascii' && format !== 'binary_little_endian' && format !== 'binary_big_endian') {
    throw new MeshError(
      'MESH_PARSE',
      `${LABEL}: format "${format}" is not ascii, binary_little_endian or binary_big_endian.`,
    );
  }
  const vertex = elements.find((e) => e.name === 'vertex');
  const face = elements.find((e) => e.name === 'face');
  if (
    !vertex ||
    !['x', 'y', 'z'].every((p) => vertex.properties.some((q) => q.name === p && q.countType === undefined))
  ) {
    throw new MeshError('MESH_PARSE', `${LABEL} has no "element vertex" with x, y and z properties.`);
  }
  checkTriangleCount(face?.count ?? 0, options.maxTriangles, LABEL);
  if (vertex.count > 3 * (options.maxTriangles ?? DEFAULT_MAX_TRIANGLES)) {
    throw new MeshError(
      'MESH_TOO_LARGE',
      `${LABEL} has ${vertex.count.toLocaleString('en-US')} vertices, more than three per allowed triangle (maxTriangles = ${(options.maxTriangles ?? DEFAULT_MAX_TRIANGLES).toLocaleString('en-US')}).`,
    );
  }
  const faces = face && face.count > 0 ? face : null;
  const indexProperty = faces
    ? (faces.properties.find((p) => p.name === 'vertex_indices') ??
      faces.properties.find((p) => p.name === 'vertex_index'))
    : undefined;
  if (faces && !indexProperty?.countType)
    throw new MeshError('MESH_PARSE', `${LABEL}: "element face" has no "vertex_indices" list.`);
  if (!faces && !options.allowPoints) throw pointCloudError(LABEL, vertex.count);

  if (format !== 'ascii') {
    const expected = elements.reduce((sum, e) => sum + e.count * e.minBytes, 0);
    const bodyBytes = bytes.byteLength - headerLength;
    if (bodyBytes < expected) {
      throw new MeshError(
        'MESH_PARSE',
        `${LABEL} is truncated: the header promises at least ${expected.toLocaleString('en-US')} bytes of data but only ${bodyBytes.toLocaleString('en-US')} follow.`,
      );
    }
  }
  const body =
    format === 'ascii'
      ? new AsciiBody(bytes, headerLength, elements)
      : new BinaryBody(bytes, headerLength, elements, format === 'binary_little_endian');
  // Everything before the vertex element (rare: a "camera" element, say) is walked over; then PLYLoader gets the
  // vertex element alone.
  const vertexSpan = body.span(vertex);
  const vertexHeader = `ply\nformat ${format} 1.0\n${vertex.lines.join('\n')}\nend_header\n`;
  const vertexFile = concat(
    new TextEncoder().encode(vertexHeader),
    new Uint8Array(bytes, vertexSpan.start, vertexSpan.end - vertexSpan.start),
  );
  let geometry: THREE.BufferGeometry;
  try {
    geometry = withFileColors(() => new PLYLoader().parse(vertexFile.buffer as ArrayBuffer));
  } catch (error) {
    throw new MeshError(
      'MESH_PARSE',
      `${LABEL} could not be read: ${error instanceof Error ? error.message : String(error)}.`,
      { cause: error },
    );
  }
  let raw;
  try {
    raw = rawMeshFromGeometry(geometry, LABEL);
  } finally {
    geometry.dispose();
  }
  if (raw.positions.length !== vertex.count * 3) {
    throw new MeshError(
      'MESH_PARSE',
      `${LABEL} is truncated: the header promises ${vertex.count} vertices but ${raw.positions.length / 3} could be read.`,
    );
  }
  if (!faces || !indexProperty) return buildPointCloud(raw.positions, raw.normals ?? null, LABEL);
  raw.index = body.faces(faces, indexProperty, options.maxTriangles);
  return buildGeometry(raw, options);
}
