import * as THREE from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { MeshError } from '../MeshError';
import { PRIMITIVE_NAMES } from './primitives';
import { parseCourseMesh } from '../formats/courseJson/parseCourseMesh';
import { buildGeometry, type BuildGeometryOptions } from '../build/buildGeometry';
import { checkTriangleCount } from '../build/checkTriangleCount';
import { rawMeshFromGeometry } from '../build/rawMeshFromGeometry';

/**
 * Builds one of PRIMITIVE_NAMES with three's geometries (about 2 units across, centred at the origin); `teapot` is
 * the course file, loaded as a separate chunk so it is not in the main bundle; `color-triangle` is the slides' colour
 * interpolation triangle (COLOR_TRIANGLE), read as course JSON like a file. maxTriangles applies; with
 * recomputeNormals the analytic normals are replaced like a file's. Rejects with MESH_UNKNOWN_PRIMITIVE.
 */
export async function createPrimitive(name: string, options: BuildGeometryOptions = {}): Promise<THREE.BufferGeometry> {
  if (name === 'teapot') {
    const module = await import('./teapot.json');
    return parseCourseMesh(module.default, options);
  }
  if (name === 'color-triangle') return parseCourseMesh(COLOR_TRIANGLE, options);
  const geometry = threePrimitive(name);
  const index = geometry.getIndex();
  try {
    checkTriangleCount(
      (index ? index.count : geometry.getAttribute('position').count) / 3,
      options.maxTriangles,
      `The "${name}" primitive`,
    );
  } catch (error) {
    geometry.dispose();
    throw error;
  }
  if (!options.recomputeNormals) return geometry;
  const rebuilt = buildGeometry(rawMeshFromGeometry(geometry, `The "${name}" primitive`), options);
  geometry.dispose();
  return rebuilt;
}

/**
 * One equilateral triangle in the plane z = 0, facing +z (the camera), corners red at the top, green at the bottom
 * left and blue at the bottom right, on the unit circle: `mode="colors"` blends them by barycentric coordinates.
 */
const COLOR_TRIANGLE = {
  vertexPositions: [0, 1, 0, -Math.sqrt(3) / 2, -0.5, 0, Math.sqrt(3) / 2, -0.5, 0],
  vertexColors: [1, 0, 0, 0, 1, 0, 0, 0, 1],
};

function threePrimitive(name: string): THREE.BufferGeometry {
  switch (name) {
    case 'sphere-low':
      return new THREE.SphereGeometry(1, 16, 8);
    case 'sphere':
      return new THREE.SphereGeometry(1, 64, 32);
    case 'cube':
      // 24 vertices, 4 per face: per-face normals, so the edges are hard.
      return new THREE.BoxGeometry(2, 2, 2);
    case 'cylinder':
      return new THREE.CylinderGeometry(1, 1, 2, 64, 1);
    case 'hollow-cylinder':
      return hollowCylinder(1, 0.6, 2, 64);
    case 'torus':
      return new THREE.TorusGeometry(1, 0.4, 32, 96);
    default:
      throw new MeshError(
        'MESH_UNKNOWN_PRIMITIVE',
        `"${name}" is not a built-in mesh; use one of ${PRIMITIVE_NAMES.map((n) => `"${n}"`).join(', ')}, or a URL.`,
      );
  }
}

/** An open tube with an inner wall facing inwards and flat annulus caps; every rim is a hard edge. */
function hollowCylinder(
  outerRadius: number,
  innerRadius: number,
  height: number,
  segments: number,
): THREE.BufferGeometry {
  const outer = new THREE.CylinderGeometry(outerRadius, outerRadius, height, segments, 1, true);
  const inner = new THREE.CylinderGeometry(innerRadius, innerRadius, height, segments, 1, true);
  // Turn the inner wall inside out: reverse the winding and the normals.
  const index = inner.getIndex();
  if (index) {
    const array = index.array;
    for (let i = 0; i < array.length; i += 3) {
      const b = array[i + 1] as number;
      array[i + 1] = array[i + 2] as number;
      array[i + 2] = b;
    }
  }
  const normals = inner.getAttribute('normal').array;
  for (let i = 0; i < normals.length; i++) normals[i] = -(normals[i] as number);
  // RingGeometry lies in the xy plane facing +z; with 64 (any multiple of 4) segments its rims meet the walls' vertices.
  const top = new THREE.RingGeometry(innerRadius, outerRadius, segments, 1)
    .rotateX(-Math.PI / 2)
    .translate(0, height / 2, 0);
  const bottom = new THREE.RingGeometry(innerRadius, outerRadius, segments, 1)
    .rotateX(Math.PI / 2)
    .translate(0, -height / 2, 0);
  const parts = [outer, inner, top, bottom];
  const merged = mergeGeometries(parts);
  for (const part of parts) part.dispose();
  if (!merged) throw new MeshError('MESH_PARSE', 'Internal error: the hollow cylinder parts could not be merged.');
  return merged;
}
