import * as THREE from 'three';
import { positionBounds } from '../build/positionBounds';
import { MeshError } from '../MeshError';

export { isPointCloud, pointCloudError } from './isPointCloud';

/**
 * A point cloud for `mode="points"`: one point per vertex, with position and a unit normal, and an empty index so the
 * triangles and lines of the other modes draw nothing rather than a soup of its points. The file's normals light each
 * point; without them each point takes the direction from the cloud's bounding-box centre to the point (the normal of
 * a sphere around the cloud: a roughly convex scan is lit on the side that faces the light, a point at the centre
 * faces +z). A zero or non-finite normal in the file is replaced the same way. Throws MeshError for no points or a
 * position that is not finite.
 */
export function buildPointCloud(
  positions: Float32Array,
  normals: Float32Array | null,
  label: string,
): THREE.BufferGeometry {
  const count = Math.floor(positions.length / 3);
  if (count === 0) throw new MeshError('MESH_EMPTY', `${label} has no vertices.`);
  for (let i = 0; i < count * 3; i++) {
    if (!Number.isFinite(positions[i])) {
      throw new MeshError(
        'MESH_NAN',
        `${label}: point ${Math.floor(i / 3)} has a coordinate that is not a finite number.`,
      );
    }
  }
  const [minX, minY, minZ, maxX, maxY, maxZ] = positionBounds(positions.subarray(0, count * 3));
  const cx = ((minX as number) + (maxX as number)) / 2,
    cy = ((minY as number) + (maxY as number)) / 2,
    cz = ((minZ as number) + (maxZ as number)) / 2;
  const out = new Float32Array(count * 3);
  for (let i = 0; i < count * 3; i += 3) {
    let x = normals ? (normals[i] as number) : 0;
    let y = normals ? (normals[i + 1] as number) : 0;
    let z = normals ? (normals[i + 2] as number) : 0;
    let length = Math.hypot(x, y, z);
    if (!(length > 0 && Number.isFinite(length))) {
      x = (positions[i] as number) - cx;
      y = (positions[i + 1] as number) - cy;
      z = (positions[i + 2] as number) - cz;
      length = Math.hypot(x, y, z);
      if (!(length > 0)) {
        x = 0;
        y = 0;
        z = length = 1;
      }
    }
    out[i] = x / length;
    out[i + 1] = y / length;
    out[i + 2] = z / length;
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute(
    'position',
    new THREE.BufferAttribute(positions.length === count * 3 ? positions : positions.slice(0, count * 3), 3),
  );
  geometry.setAttribute('normal', new THREE.BufferAttribute(out, 3));
  geometry.setIndex(new THREE.BufferAttribute(new Uint16Array(0), 1));
  geometry.userData.pointCloud = true;
  return geometry;
}
