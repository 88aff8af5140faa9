import { BoxGeometry, SphereGeometry, type BufferGeometry } from 'three';

/**
 * Geometries the harness builds by name; the Node side of a test builds the very same ones to compute the pixels it
 * expects. The sphere's columns are turned by a third of a segment and it has an odd number of rows, so the centre
 * of the view falls inside a triangle, well away from its edges, and not on a vertex or a diagonal.
 */
export const TEST_GEOMETRIES = {
  sphere: (): BufferGeometry => new SphereGeometry(1, 48, 25, (2 * Math.PI) / 48 / 3),
  cube: (): BufferGeometry => new BoxGeometry(1, 1, 1),
  /** A coarser sphere with neither normals nor texture coordinates: the component computes its normals. */
  'bare-sphere': (): BufferGeometry => {
    const geometry = new SphereGeometry(1, 28, 15, 0.1);
    geometry.deleteAttribute('normal');
    geometry.deleteAttribute('uv');
    return geometry;
  },
};

/** A name of `TEST_GEOMETRIES`. */
export type TestGeometryName = keyof typeof TEST_GEOMETRIES;
