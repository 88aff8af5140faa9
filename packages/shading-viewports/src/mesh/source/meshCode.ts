import type { SourceKind } from './sourceKind';

// Each kind of source loads its own code on first use (bench/README.md, "Size"): an app that passes geometries does
// not download the file parsers, and one that loads files does not download the primitives.

/** The chunks of the mesh pipeline, each loaded on first use. */
export const MESH_CODE = {
  primitive: () => import('../primitives/createPrimitive'),
  fetch: () => import('./fetchMeshBytes'),
  bytes: () => import('../formats/parseMeshBytes'),
  geometry: () => import('../build/fromBufferGeometry'),
  files: () => import('./loadMeshFiles'),
  course: () => import('../formats/courseJson/parseCourseMesh'),
};

/** The chunks each kind of source needs. */
export const CODE_FOR_KIND: Readonly<Record<SourceKind, readonly (keyof typeof MESH_CODE)[]>> = {
  primitive: ['primitive'],
  word: [],
  url: ['fetch', 'bytes'],
  geometry: ['geometry'],
  bytes: ['bytes'],
  files: ['files'],
  blob: ['bytes'],
  course: ['course'],
  none: [],
};
