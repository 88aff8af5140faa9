import * as THREE from 'three';
import { MeshError } from '../MeshError';
import { buildGeometry, type BuildGeometryOptions } from './buildGeometry';
import { checkTriangleCount } from './checkTriangleCount';
import type { CreasedNormals } from './computeCreasedNormals';
import { isColorAttribute, rgbFloats, viewFloats } from './readFloats';
import { buildPointCloud, isPointCloud } from '../modes/pointCloud';

/**
 * A new geometry for a user's BufferGeometry, which is never mutated: the new one shares the user's attribute
 * objects (and index when no triangle is dropped) and adds computed normals as a new attribute when the user's has
 * none. Only when a crease must split a vertex that the user's index shares are position, uv and color copied. A
 * `color` of 3 or 4 components becomes float RGB: shared when it is already plain Float32 RGB, else converted.
 */
export function fromBufferGeometry(
  source: THREE.BufferGeometry,
  options: BuildGeometryOptions = {},
): THREE.BufferGeometry {
  const label = 'The BufferGeometry';
  // A point cloud that loadMesh made (with allowPoints) stays one: its caller asked for points.
  if (isPointCloud(source)) {
    const position = source.getAttribute('position') as THREE.BufferAttribute | undefined;
    const normal = source.getAttribute('normal') as THREE.BufferAttribute | undefined;
    if (!position || position.itemSize !== 3 || !normal || normal.count !== position.count) {
      throw new MeshError(
        'MESH_FORMAT',
        `${label} is marked as a point cloud but lacks a position and a normal per point.`,
      );
    }
    return buildPointCloud(viewFloats(position).slice(), viewFloats(normal), label);
  }
  const position = source.getAttribute('position') as
    THREE.BufferAttribute | THREE.InterleavedBufferAttribute | undefined;
  if (!position) throw new MeshError('MESH_FORMAT', `${label} has no "position" attribute.`);
  if (position.itemSize !== 3) {
    throw new MeshError(
      'MESH_LENGTH',
      `${label}'s "position" attribute has itemSize ${position.itemSize}; it must be 3 (x, y, z).`,
    );
  }
  const vertexCount = position.count;
  const sourceIndex = source.getIndex();
  const triangles = sourceIndex ? Math.floor(sourceIndex.count / 3) : Math.floor(vertexCount / 3);
  checkTriangleCount(triangles, options.maxTriangles, label);

  // Read where they are, not copied: validation only reads them, and copies of a big mesh cost more than the checks.
  const positions = viewFloats(position);
  const normal = source.getAttribute('normal') as THREE.BufferAttribute | THREE.InterleavedBufferAttribute | undefined;
  const uv = source.getAttribute('uv') as THREE.BufferAttribute | THREE.InterleavedBufferAttribute | undefined;
  if (normal && (normal.itemSize !== 3 || normal.count !== vertexCount)) {
    throw new MeshError(
      'MESH_LENGTH',
      `${label}'s "normal" attribute has ${normal.count} items of size ${normal.itemSize}; it needs ${vertexCount} of size 3.`,
    );
  }
  if (uv && (uv.itemSize !== 2 || uv.count !== vertexCount)) {
    throw new MeshError(
      'MESH_LENGTH',
      `${label}'s "uv" attribute has ${uv.count} items of size ${uv.itemSize}; it needs ${vertexCount} of size 2.`,
    );
  }
  const color = source.getAttribute('color') as THREE.BufferAttribute | THREE.InterleavedBufferAttribute | undefined;
  if (color && !isColorAttribute(color, vertexCount)) {
    throw new MeshError(
      'MESH_LENGTH',
      `${label}'s "color" attribute has ${color.count} items of size ${color.itemSize}; it needs ${vertexCount} of size 3 (RGB) or 4 (RGBA).`,
    );
  }
  const uvs = uv ? viewFloats(uv) : null;
  const colors = color ? rgbFloats(color) : null;
  // The user's own attribute when it already is float RGB; else the converted copy, once, for every path below.
  const colorAttribute =
    color && colors
      ? colors === (color as THREE.BufferAttribute).array
        ? color
        : new THREE.BufferAttribute(colors, 3)
      : undefined;
  const index = sourceIndex ? indexValues(sourceIndex) : null;
  const useGivenNormals = normal !== undefined && !options.recomputeNormals;

  // Validate everything (finite, lengths, index range, at least one real triangle), writing nothing into the source.
  let creased: CreasedNormals | undefined;
  const checked = buildGeometry(
    { positions, normals: useGivenNormals && normal ? viewFloats(normal) : null, uvs, colors, index, label },
    options,
    (result) => {
      creased = result;
    },
  );

  const result = new THREE.BufferGeometry();
  result.name = source.name;
  if (useGivenNormals && normal) {
    checked.dispose();
    result.setAttribute('position', position);
    result.setAttribute('normal', normal);
    if (uv) result.setAttribute('uv', uv);
    if (colorAttribute) result.setAttribute('color', colorAttribute);
    const checkedIndex = checked.getIndex();
    const dropped = checkedIndex !== null && checkedIndex.count !== (sourceIndex ? sourceIndex.count : vertexCount);
    if (sourceIndex && !dropped) result.setIndex(sourceIndex);
    else if (checkedIndex) result.setIndex(checkedIndex);
    return result;
  }

  // Normals computed: share position (and uv) when every new vertex maps to its own source vertex.
  if (!creased || !creased.sourceIsInjective) return checked;
  checked.dispose();
  const normals = new Float32Array(vertexCount * 3);
  for (let v = 0; v < vertexCount; v++) normals[3 * v + 2] = 1; // unused vertices still get a unit normal
  const remapped = new Uint32Array(creased.index.length);
  for (let n = 0; n < creased.source.length; n++) {
    const s = creased.source[n] as number;
    normals[3 * s] = creased.normals[3 * n] as number;
    normals[3 * s + 1] = creased.normals[3 * n + 1] as number;
    normals[3 * s + 2] = creased.normals[3 * n + 2] as number;
  }
  for (let i = 0; i < remapped.length; i++) remapped[i] = creased.source[creased.index[i] as number] as number;
  result.setAttribute('position', position);
  result.setAttribute('normal', new THREE.BufferAttribute(normals, 3));
  if (uv) result.setAttribute('uv', uv);
  if (colorAttribute) result.setAttribute('color', colorAttribute);
  result.setIndex(new THREE.BufferAttribute(vertexCount <= 65535 ? Uint16Array.from(remapped) : remapped, 1));
  return result;
}

/** The index's own integer array when it is a plain one (read only), else its values read through getX. */
function indexValues(index: THREE.BufferAttribute): ArrayLike<number> {
  const { array } = index;
  if ((array instanceof Uint16Array || array instanceof Uint32Array) && array.length === index.count) return array;
  return Array.from({ length: index.count }, (_, i) => index.getX(i));
}
