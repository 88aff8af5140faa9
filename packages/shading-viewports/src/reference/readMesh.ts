import type { BufferGeometry } from 'three';

/** A triangle mesh as flat arrays, with the transform the component uses to fit it in view. */
export interface ReferenceMesh {
  /** x, y, z per vertex, in the geometry's own (object) space. */
  positions: ArrayLike<number>;
  /** x, y, z per vertex, or null when the geometry has no normals (flat shading does not need them). */
  normals: ArrayLike<number> | null;
  /** Red, green, blue per vertex (the `color` attribute; alpha dropped), or null when the geometry has none. */
  colors: ArrayLike<number> | null;
  /** Three vertex numbers per triangle (for a non-indexed geometry: 0, 1, 2, 3, 4, 5, ...). */
  indices: Uint32Array;
  /** Centre of the bounding box, which the component moves to the origin. */
  center: readonly [number, number, number];
  /** Radius of the bounding sphere around that centre, which the component scales to 1. */
  radius: number;
}

/**
 * Reads a `THREE.BufferGeometry` into plain arrays and measures it the way the component does (`useMeshGeometry`):
 * three's `computeBoundingSphere` takes the centre of the bounding box and the largest distance of a vertex from
 * it, and the component then draws the mesh translated by −centre and scaled by 1 / radius.
 */
export function readMesh(geometry: BufferGeometry): ReferenceMesh {
  const position = geometry.getAttribute('position');
  if (!position || position.itemSize !== 3)
    throw new Error('renderReference: the geometry needs a "position" attribute with 3 components');
  const normal = geometry.getAttribute('normal');
  if (normal && (normal.itemSize !== 3 || normal.count !== position.count)) {
    throw new Error('renderReference: the "normal" attribute must have 3 components and one entry per vertex');
  }
  const color = geometry.getAttribute('color');
  if (color && ((color.itemSize !== 3 && color.itemSize !== 4) || color.count !== position.count)) {
    throw new Error('renderReference: the "color" attribute must have 3 or 4 components and one entry per vertex');
  }

  // Attributes may be interleaved or normalised integers; reading through getX/getY/getZ handles every layout.
  const positions = new Float64Array(position.count * 3);
  for (let i = 0; i < position.count; i++) {
    positions[3 * i] = position.getX(i);
    positions[3 * i + 1] = position.getY(i);
    positions[3 * i + 2] = position.getZ(i);
  }
  let normals: Float64Array | null = null;
  if (normal) {
    normals = new Float64Array(normal.count * 3);
    for (let i = 0; i < normal.count; i++) {
      normals[3 * i] = normal.getX(i);
      normals[3 * i + 1] = normal.getY(i);
      normals[3 * i + 2] = normal.getZ(i);
    }
  }

  let colors: Float64Array | null = null;
  if (color) {
    colors = new Float64Array(color.count * 3);
    for (let i = 0; i < color.count; i++) {
      colors[3 * i] = color.getX(i);
      colors[3 * i + 1] = color.getY(i);
      colors[3 * i + 2] = color.getZ(i);
    }
  }

  // An index lists three vertices per triangle; without one, every three consecutive vertices make a triangle.
  const index = geometry.getIndex();
  const indices = new Uint32Array(index ? index.count - (index.count % 3) : position.count - (position.count % 3));
  for (let i = 0; i < indices.length; i++) indices[i] = index ? index.getX(i) : i;

  geometry.computeBoundingSphere();
  const sphere = geometry.boundingSphere;
  if (!sphere || !(sphere.radius > 0) || !Number.isFinite(sphere.radius)) {
    throw new Error('renderReference: the mesh has no extent (all its vertices are at one point)');
  }
  return {
    positions,
    normals,
    colors,
    indices,
    center: [sphere.center.x, sphere.center.y, sphere.center.z],
    radius: sphere.radius,
  };
}
