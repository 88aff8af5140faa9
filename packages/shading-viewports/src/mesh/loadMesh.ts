import type * as THREE from 'three';
import { MeshError } from './MeshError';
import type { MeshFormat } from './MeshFormat';
import type { CourseMesh } from './parseCourseMesh';
import { isPrimitiveName, PRIMITIVE_NAMES } from './primitives';
import type { BuildGeometryOptions } from './buildGeometry';
import type { ParseMeshBytesContext } from './parseMeshBytes';

export type { MeshFormat } from './MeshFormat';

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

const FORMATS: readonly string[] = ['course-json', 'obj', 'stl', 'ply', 'gltf', 'glb', 'three-json'];

// Each kind of source loads its own code on first use (bench/README.md, "Size"): an app that passes geometries does
// not download the file parsers, and one that loads files does not download the primitives.

/**
 * Loads any mesh a user brings into a new THREE.BufferGeometry the caller owns (and disposes): position and normal
 * (Float32), uv when the source has it, usually indexed, triangles only, not centred or scaled. Never throws;
 * every failure rejects with a MeshError whose code is stable and whose message says what to fix.
 */
export async function loadMesh(source: MeshSource, options: LoadMeshOptions = {}): Promise<THREE.BufferGeometry> {
  try {
    return await load(source, options ?? {});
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

async function load(source: MeshSource, options: LoadMeshOptions): Promise<THREE.BufferGeometry> {
  const { signal, onProgress } = options;
  throwIfAborted(signal);
  if (options.format !== undefined && !FORMATS.includes(options.format)) {
    throw new MeshError('MESH_FORMAT', `format "${String(options.format)}" is not one of ${FORMATS.map((f) => `"${f}"`).join(', ')}.`);
  }
  const build: BuildGeometryOptions = {};
  if (typeof options.maxTriangles === 'number' && options.maxTriangles >= 0) build.maxTriangles = options.maxTriangles;
  if (typeof options.creaseAngle === 'number' && Number.isFinite(options.creaseAngle)) build.creaseAngle = options.creaseAngle;
  if (options.recomputeNormals) build.recomputeNormals = true;
  if (options.allowPoints) build.allowPoints = true;
  const parsePhase = async <T>(total: number, run: () => T | Promise<T>): Promise<T> => {
    onProgress?.({ phase: 'parse', loaded: 0, total });
    const result = await abortable(Promise.resolve().then(run), signal, 'the mesh');
    onProgress?.({ phase: 'parse', loaded: total, total });
    return result;
  };

  if (typeof source === 'string') {
    if (isPrimitiveName(source)) {
      const { createPrimitive } = await import('./createPrimitive');
      throwIfAborted(signal);
      return afterParse(await createPrimitive(source, build), signal);
    }
    if (!source.includes('/') && !source.includes('.')) {
      throw new MeshError(
        'MESH_UNKNOWN_PRIMITIVE',
        `"${source}" is neither a built-in mesh nor a URL; use one of ${PRIMITIVE_NAMES.map((n) => `"${n}"`).join(', ')}, or a URL such as "./models/bunny.obj".`,
      );
    }
    const [{ fetchMeshBytes }, { parseMeshBytes }] = await Promise.all([import('./fetchMeshBytes'), import('./parseMeshBytes')]);
    throwIfAborted(signal);
    const bytes = await fetchMeshBytes(source, signal, onProgress);
    throwIfAborted(signal);
    return afterParse(await parsePhase(bytes.byteLength, () => parseMeshBytes(bytes, { ...formatContext(options), name: source }, build)), signal);
  }
  if (isBufferGeometry(source)) {
    const { fromBufferGeometry } = await import('./fromBufferGeometry');
    return afterParse(await parsePhase(1, () => fromBufferGeometry(source, build)), signal);
  }
  if (isArrayBuffer(source) || ArrayBuffer.isView(source)) {
    const bytes = isArrayBuffer(source) ? source : copyView(source as ArrayBufferView);
    const { parseMeshBytes } = await import('./parseMeshBytes');
    return afterParse(await parsePhase(bytes.byteLength, () => parseMeshBytes(bytes, formatContext(options), build)), signal);
  }
  if (Array.isArray(source) || (typeof FileList !== 'undefined' && source instanceof FileList)) {
    const { loadMeshFiles } = await import('./loadMeshFiles');
    return afterParse(await loadMeshFiles(source as ArrayLike<unknown>, formatContext(options), build, parsePhase, onProgress), signal);
  }
  if (typeof Blob !== 'undefined' && source instanceof Blob) {
    const name = typeof File !== 'undefined' && source instanceof File ? source.name : undefined;
    const bytes = await abortable(source.arrayBuffer(), signal, name ?? 'the file');
    onProgress?.({ phase: 'download', loaded: bytes.byteLength, total: bytes.byteLength });
    throwIfAborted(signal);
    const context = name ? { ...formatContext(options), name } : formatContext(options);
    const { parseMeshBytes } = await import('./parseMeshBytes');
    return afterParse(await parsePhase(bytes.byteLength, () => parseMeshBytes(bytes, context, build)), signal);
  }
  if (typeof source === 'object' && source !== null) {
    const { parseCourseMesh } = await import('./parseCourseMesh');
    return afterParse(await parsePhase(1, () => parseCourseMesh(source, build)), signal);
  }
  throw new MeshError(
    'MESH_FORMAT',
    `loadMesh cannot read ${source === null ? 'null' : typeof source}; pass a primitive name, a URL, a File (or several), a Blob, an ArrayBuffer, a course mesh object or a BufferGeometry.`,
  );
}

function formatContext(options: LoadMeshOptions): ParseMeshBytesContext {
  const context: ParseMeshBytesContext = options.format ? { format: options.format } : {};
  if (options.signal) context.signal = options.signal;
  if (typeof options.dracoPath === 'string' && options.dracoPath) context.dracoPath = options.dracoPath;
  return context;
}

/** A geometry finished after the signal fired is disposed, and the call rejects as aborted. */
function afterParse(geometry: THREE.BufferGeometry, signal: AbortSignal | undefined): THREE.BufferGeometry {
  if (signal?.aborted) {
    geometry.dispose();
    throwIfAborted(signal);
  }
  return geometry;
}

function isBufferGeometry(value: unknown): value is THREE.BufferGeometry {
  // Duck-typed: a second copy of three in the app would fail an instanceof check.
  return typeof value === 'object' && value !== null && (value as { isBufferGeometry?: unknown }).isBufferGeometry === true;
}

function isArrayBuffer(value: unknown): value is ArrayBuffer {
  // The tag also matches buffers from another realm (an iframe, a worker's transfer), which fail instanceof.
  return value instanceof ArrayBuffer || Object.prototype.toString.call(value) === '[object ArrayBuffer]';
}

function copyView(view: ArrayBufferView): ArrayBuffer {
  const copy = new Uint8Array(view.byteLength);
  copy.set(new Uint8Array(view.buffer, view.byteOffset, view.byteLength));
  return copy.buffer;
}

function throwIfAborted(signal: AbortSignal | undefined): void {
  if (signal?.aborted) throw new MeshError('MESH_ABORTED', 'Loading the mesh was aborted.', { cause: signal.reason });
}

function abortable<T>(promise: Promise<T>, signal: AbortSignal | undefined, what: string): Promise<T> {
  if (!signal) return promise;
  return new Promise<T>((resolve, reject) => {
    const onAbort = (): void => reject(new MeshError('MESH_ABORTED', `Reading ${what} was aborted.`, { cause: signal.reason }));
    if (signal.aborted) return onAbort();
    signal.addEventListener('abort', onAbort, { once: true });
    promise.then(
      (value) => {
        signal.removeEventListener('abort', onAbort);
        resolve(value);
      },
      (error: unknown) => {
        signal.removeEventListener('abort', onAbort);
        reject(error);
      },
    );
  });
}

/** Anything that escaped a parser becomes MESH_PARSE with its message; an abort wins over other failures. */
function toMeshError(error: unknown, signal: AbortSignal | undefined): MeshError {
  if (error instanceof MeshError) return error;
  if (signal?.aborted) return new MeshError('MESH_ABORTED', 'Loading the mesh was aborted.', { cause: error });
  const message = error instanceof Error ? error.message : String(error);
  return new MeshError('MESH_PARSE', `The mesh could not be read: ${message}`, { cause: error });
}
