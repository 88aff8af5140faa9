import type * as THREE from 'three';
import { MeshError } from '../MeshError';
import type { RawMesh } from './buildGeometry';
import { isColorAttribute, rgbFloats, viewFloats } from './readFloats';

type AnyAttribute = THREE.BufferAttribute | THREE.InterleavedBufferAttribute;

/**
 * The arrays of a geometry a loader made for us (position, and normal / uv / color when present and well-formed), for
 * buildGeometry: its own Float32 arrays, handed over rather than copied (the caller drops the geometry once the mesh
 * is built, and buildGeometry only reads them), or Float32 copies read through three's accessors when an attribute
 * is interleaved or normalized (a colour of four components loses its alpha). `useNormals: false` ignores the normals (an STL's facet normals are per face, not per
 * vertex). Never for a user's geometry: fromBufferGeometry shares those attributes without taking them.
 */
export function rawMeshFromGeometry(geometry: THREE.BufferGeometry, label: string, useNormals = true): RawMesh {
  const position = geometry.getAttribute('position') as AnyAttribute | undefined;
  if (!position || position.count === 0) throw new MeshError('MESH_EMPTY', `${label} has no vertices.`);
  if (position.itemSize !== 3) {
    throw new MeshError(
      'MESH_LENGTH',
      `${label}: positions have ${position.itemSize} components per vertex; they must have 3 (x, y, z).`,
    );
  }
  const normal = geometry.getAttribute('normal') as AnyAttribute | undefined;
  const uv = geometry.getAttribute('uv') as AnyAttribute | undefined;
  const color = geometry.getAttribute('color') as AnyAttribute | undefined;
  const index = geometry.getIndex();
  return {
    positions: viewFloats(position),
    normals:
      useNormals && normal && normal.itemSize === 3 && normal.count === position.count ? viewFloats(normal) : null,
    uvs: uv && uv.itemSize === 2 && uv.count === position.count ? viewFloats(uv) : null,
    colors: color && isColorAttribute(color, position.count) ? rgbFloats(color) : null,
    index: index ? readIndex(index) : null,
    label,
  };
}

function readIndex(index: THREE.BufferAttribute): ArrayLike<number> {
  const array = index.array as ArrayLike<number>;
  return array.length === index.count ? array : Array.from({ length: index.count }, (_, i) => index.getX(i));
}
