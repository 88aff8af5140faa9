import type * as THREE from 'three';
import { MeshError } from './MeshError';
import type { MeshFormat } from './formats/MeshFormat';
import { CODE_FOR_KIND, MESH_CODE } from './source/meshCode';
import type { CourseMesh } from './formats/courseJson/parseCourseMesh';
import { sourceKind } from './source/sourceKind';

export type { MeshFormat } from './formats/MeshFormat';

/**
 * Anything loadMesh accepts: a primitive name or URL, a file, several files (a .gltf with its .bin and images, as a
 * picker or a drop hands them over), bytes, a course mesh object, or a geometry.
 */
export type MeshSource = string | File | Blob | readonly File[] | FileList | ArrayBuffer | CourseMesh | THREE.BufferGeometry;

/** Options of loadMesh. */
export interface LoadMeshOptions {
  /** Aborting rejects with MeshError('MESH_ABORTED'), default: none. */
  signal?: AbortSignal;
  /** The file format; overrides the extension and content sniffing, default: detected. */
  format?: MeshFormat;
  /** Meshes with more triangles reject with MESH_TOO_LARGE before big arrays are allocated, default: 5 000 000. */
  maxTriangles?: number;
  /** Faces meeting at a larger angle (degrees) keep a hard edge when normals are computed, default: 60. */
  creaseAngle?: number;
  /** Compute normals even when the file has them, default: false (the file's normals are used as given). */
  recomputeNormals?: boolean;
  /**
   * Let a file without faces (a PLY point cloud) load as points, for `mode="points"`, instead of rejecting with
   * MESH_EMPTY, default: false. The geometry then has an empty index and `userData.pointCloud === true`.
   */
  allowPoints?: boolean;
  /**
   * Folder URL of the Draco decoder (draco_wasm_wrapper.js and draco_decoder.wasm), fetched only when a
   * Draco-compressed glTF comes, default: the copy shipped in the package's dist/draco/.
   */
  dracoPath?: string;
  /** Progress: 'download' counts bytes (total from content-length when known), 'parse' goes 0 → total, default: none. */
  onProgress?: (p: { phase: 'download' | 'parse'; loaded: number; total?: number }) => void;
}

/**
 * Loads any mesh a user brings into a new THREE.BufferGeometry the caller owns (and disposes): position and normal
 * (Float32), uv when the source has it, usually indexed, triangles only, not centred or scaled. Never throws;
 * every failure rejects with a MeshError whose code is stable and whose message says what to fix.
 */
export async function loadMesh(source: MeshSource, options: LoadMeshOptions = {}): Promise<THREE.BufferGeometry> {
  try {
    const kind = sourceKind(source);
    // The reader and the code of this kind of source download side by side; a chunk that fails is reported by the reader.
    for (const code of CODE_FOR_KIND[kind]) MESH_CODE[code]().catch(() => undefined);
    const { readMeshSource } = await import('./source/readMeshSource');
    return await readMeshSource(source, options ?? {}, kind);
  } catch (error) {
    let signal: AbortSignal | undefined;
    try {
      signal = options?.signal;
    } catch {
      // An options object whose getter throws: the error itself is what gets reported.
    }
    throw toMeshError(error, signal);
  }
}

/** Anything that escaped a parser becomes MESH_PARSE with its message; an abort wins over other failures. */
function toMeshError(error: unknown, signal: AbortSignal | undefined): MeshError {
  if (error instanceof MeshError) return error;
  if (signal?.aborted) return new MeshError('MESH_ABORTED', 'Loading the mesh was aborted.', { cause: error });
  const message = error instanceof Error ? error.message : String(error);
  return new MeshError('MESH_PARSE', `The mesh could not be read: ${message}`, { cause: error });
}
