import type { BufferGeometry } from 'three';
import { MeshError } from '../MeshError';

// Small on purpose: the component imports these to tell a point cloud from a mesh without loading any parser.

/**
 * Whether a geometry from loadMesh is a point cloud (loaded with `allowPoints`): it has points but no triangles, so
 * only `mode="points"` shows it.
 */
export function isPointCloud(geometry: BufferGeometry): boolean {
  return geometry.userData.pointCloud === true;
}

/** The MESH_EMPTY error for a point cloud that is to be drawn as triangles or lines; `label` names it ("The PLY file"). */
export function pointCloudError(label: string, pointCount: number): MeshError {
  return new MeshError(
    'MESH_EMPTY',
    `${label} has no faces: it is a point cloud of ${pointCount.toLocaleString('en-US')} points. Show it with mode="points" (the panel's mode, or the mode prop / attribute); triangles and lines need faces.`,
  );
}
