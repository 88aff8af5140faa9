/** Why a mesh could not be loaded; stable strings that callers may switch on. */
export type MeshErrorCode =
  /** The URL could not be downloaded (network failure or an HTTP error status). */
  | 'MESH_FETCH'
  /** The bytes are in a known format but the file is broken (a loader threw, a truncated file). */
  | 'MESH_PARSE'
  /** The format is unknown or could not be recognised from the name or the content. */
  | 'MESH_FORMAT'
  /** A triangle refers to a vertex that does not exist, or an index is not an integer. */
  | 'MESH_INDEX_RANGE'
  /** An array has the wrong length (positions not a multiple of 3, normals not one per vertex, …). */
  | 'MESH_LENGTH'
  /** The mesh has no triangle with a non-zero area. */
  | 'MESH_EMPTY'
  /** The mesh has more triangles than `maxTriangles`. */
  | 'MESH_TOO_LARGE'
  /** A number is missing, not a number, NaN or infinite. */
  | 'MESH_NAN'
  /** A bare name that is not one of the built-in primitives. */
  | 'MESH_UNKNOWN_PRIMITIVE'
  /** The mesh has no vertex colours, and `mode="colors"` is to draw them (reported by the component, not by loadMesh). */
  | 'MESH_NO_COLORS'
  /** The caller's AbortSignal fired. */
  | 'MESH_ABORTED';

/** The only error loadMesh and parseCourseMesh ever reject or throw with: a stable code and a message saying what to fix. */
export class MeshError extends Error {
  /** The stable reason, for code that reacts to the failure. */
  readonly code: MeshErrorCode;

  constructor(code: MeshErrorCode, message: string, options?: { cause?: unknown }) {
    super(message, options?.cause === undefined ? undefined : { cause: options.cause });
    this.name = 'MeshError';
    this.code = code;
  }
}
