import type * as THREE from 'three';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { MeshError } from '../../MeshError';
import { buildGeometry, type BuildGeometryOptions } from '../../build/buildGeometry';
import { checkTriangleCount } from '../../build/checkTriangleCount';
import { rawMeshFromGeometry } from '../../build/rawMeshFromGeometry';

const LABEL = 'The STL file';

/**
 * Reads binary or ASCII STL with three's STLLoader. Binary is recognised by its exact size (84 + 50 × n bytes; the
 * header count is checked against maxTriangles first), ASCII by "solid" and its facet/vertex counts. STL facet
 * normals are per face, so vertex normals are always computed: split vertices welded, creases kept hard.
 */
export function parseStl(bytes: ArrayBuffer, options: BuildGeometryOptions = {}): THREE.BufferGeometry {
  const view = new DataView(bytes);
  const headerCount = bytes.byteLength >= 84 ? view.getUint32(80, true) : -1;
  const isBinary = headerCount >= 0 && 84 + 50 * headerCount === bytes.byteLength;
  if (isBinary) {
    checkTriangleCount(headerCount, options.maxTriangles, LABEL);
    if (headerCount === 0) throw new MeshError('MESH_EMPTY', `${LABEL} is a binary STL with 0 triangles.`);
  } else {
    const text = new TextDecoder().decode(bytes);
    if (!/^\s*solid/.test(text)) {
      const sizes =
        headerCount >= 0
          ? `its header announces ${headerCount.toLocaleString('en-US')} triangles, which needs ${(84 + 50 * headerCount).toLocaleString('en-US')} bytes, but the file has ${bytes.byteLength.toLocaleString('en-US')}`
          : `it has only ${bytes.byteLength} bytes, less than a binary STL header (84)`;
      throw new MeshError(
        'MESH_PARSE',
        `${LABEL} is neither binary STL (${sizes}; truncated?) nor ASCII STL (which starts with "solid").`,
      );
    }
    const facets = count(text, /\bfacet\b/g);
    checkTriangleCount(facets, options.maxTriangles, LABEL);
    const vertices = count(text, /\bvertex\b/g);
    if (facets === 0) throw new MeshError('MESH_EMPTY', `${LABEL} is an ASCII STL without any "facet".`);
    if (vertices !== facets * 3 || count(text, /\bendfacet\b/g) !== facets) {
      throw new MeshError(
        'MESH_PARSE',
        `${LABEL} (ASCII) has ${facets} "facet" blocks and ${vertices} "vertex" lines; each facet needs exactly 3 vertices and an "endfacet" (truncated file?).`,
      );
    }
  }
  let geometry: THREE.BufferGeometry;
  try {
    geometry = new STLLoader().parse(bytes);
  } catch (error) {
    throw new MeshError(
      'MESH_PARSE',
      `${LABEL} could not be read: ${error instanceof Error ? error.message : String(error)}.`,
      { cause: error },
    );
  }
  try {
    return buildGeometry(rawMeshFromGeometry(geometry, LABEL, false), options);
  } finally {
    geometry.dispose();
  }
}

function count(text: string, pattern: RegExp): number {
  let n = 0;
  pattern.lastIndex = 0;
  while (pattern.exec(text) !== null) n++;
  return n;
}
