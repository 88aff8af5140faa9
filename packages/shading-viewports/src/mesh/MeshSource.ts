import type * as THREE from 'three';
import type { CourseMesh } from './formats/courseJson/parseCourseMesh';

/**
 * Anything loadMesh accepts: a primitive name or URL, a file, several files (a .gltf with its .bin and images, as a
 * picker or a drop hands them over), bytes, a course mesh object, or a geometry.
 */
export type MeshSource =
  string | File | Blob | readonly File[] | FileList | ArrayBuffer | CourseMesh | THREE.BufferGeometry;
