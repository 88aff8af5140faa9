import type * as THREE from 'three';
import { MeshError } from '../MeshError';
import type { RawMesh } from './buildGeometry';
import { readFloats } from './readFloats';

type AnyAttribute = THREE.BufferAttribute | THREE.InterleavedBufferAttribute;

/**
 * Float32 copies of a loader's geometry (position, and normal / uv when present and well-formed), read through
 * three's accessors so interleaved and normalized attributes work. `useNormals: false` ignores the normals
 * (an STL's facet normals are per face, not per vertex).
 */
export function rawMeshFromGeometry(geometry: THREE.BufferGeometry, label: string, useNormals = true): RawMesh {
  const position = geometry.getAttribute('position') as AnyAttribute | undefined;
  if (!position || position.count === 0) throw new MeshError('MESH_EMPTY', `${label} has no vertices.`);
  if (position.itemSize !== 3) {
    throw new MeshError('MESH_LENGTH', `${label}: positions have ${position.itemSize} components per vertex; they must have 3 (x, y, z).`);
  }
  const normal = geometry.getAttribute('normal') as AnyAttribute | undefined;
  const uv = geometry.getAttribute('uv') as AnyAttribute | undefined;
  const index = geometry.getIndex();
  return {
    positions: readFloats(position),
    normals: useNormals && normal && normal.itemSize === 3 && normal.count === position.count ? readFloats(normal) : null,
    uvs: uv && uv.itemSize === 2 && uv.count === position.count ? readFloats(uv) : null,
    index: index ? readIndex(index) : null,
    label,
  };
}

function readIndex(index: THREE.BufferAttribute): ArrayLike<number> {
  const array = index.array as ArrayLike<number>;
  return array.length === index.count ? array : Array.from({ length: index.count }, (_, i) => index.getX(i));
}
