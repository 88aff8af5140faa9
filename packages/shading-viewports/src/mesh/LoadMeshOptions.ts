import type { MeshFormat } from './formats/MeshFormat';
import type { MeshProgress } from './MeshProgress';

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
  onProgress?: (p: MeshProgress) => void;
}
