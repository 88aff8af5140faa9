import type { MESH_FORMATS } from './meshFormats';

/** The file formats loadMesh reads: the names of the registry's entries (meshFormats.ts). */
export type MeshFormat = (typeof MESH_FORMATS)[number]['name'];
