import type * as THREE from 'three';
import { MeshError } from '../MeshError';
import type { BuildGeometryOptions } from '../build/buildGeometry';
import type { LoadMeshOptions } from '../LoadMeshOptions';
import { MESH_CODE } from './meshCode';
import { formatEntry } from '../formats/formatEntry';
import type { ParseMeshBytesContext } from '../formats/parseMeshBytes';
import type { CourseMesh } from '../formats/courseJson/parseCourseMesh';
import { PRIMITIVE_NAMES } from '../primitives/primitives';
import { isArrayBuffer, type SourceKind } from './sourceKind';

// Loaded with the code of the first mesh's kind (mesh/loadMesh.ts); the options' checks and the kinds' sentences.

/** What loadMesh does once this code has loaded: checks the options, then reads `source`, of `kind`, with that kind's code. */
export async function readMeshSource(
  source: unknown,
  options: LoadMeshOptions,
  kind: SourceKind,
): Promise<THREE.BufferGeometry> {
  const { signal, onProgress } = options;
  throwIfAborted(signal);
  // The registry's entry, or MESH_FORMAT with the list of names.
  if (options.format !== undefined) formatEntry(options.format);
  const build: BuildGeometryOptions = {};
  if (typeof options.maxTriangles === 'number' && options.maxTriangles >= 0) build.maxTriangles = options.maxTriangles;
  if (typeof options.creaseAngle === 'number' && Number.isFinite(options.creaseAngle))
    build.creaseAngle = options.creaseAngle;
  if (options.recomputeNormals) build.recomputeNormals = true;
  if (options.allowPoints) build.allowPoints = true;
  const parsePhase = async <T>(total: number, run: () => T | Promise<T>): Promise<T> => {
    onProgress?.({ phase: 'parse', loaded: 0, total });
    const result = await abortable(Promise.resolve().then(run), signal, 'the mesh');
    onProgress?.({ phase: 'parse', loaded: total, total });
    return result;
  };

  switch (kind) {
    case 'primitive': {
      const { createPrimitive } = await MESH_CODE.primitive();
      throwIfAborted(signal);
      return afterParse(await createPrimitive(source as string, build), signal);
    }
    case 'word':
      throw new MeshError(
        'MESH_UNKNOWN_PRIMITIVE',
        `"${source as string}" is neither a built-in mesh nor a URL; use one of ${PRIMITIVE_NAMES.map((n) => `"${n}"`).join(', ')}, or a URL such as "./models/bunny.obj".`,
      );
    case 'url': {
      const url = source as string;
      const [{ fetchMeshBytes }, { parseMeshBytes }] = await Promise.all([MESH_CODE.fetch(), MESH_CODE.bytes()]);
      throwIfAborted(signal);
      const bytes = await fetchMeshBytes(url, signal, onProgress);
      throwIfAborted(signal);
      return afterParse(
        await parsePhase(bytes.byteLength, () =>
          parseMeshBytes(bytes, { ...formatContext(options), name: url }, build),
        ),
        signal,
      );
    }
    case 'geometry': {
      const { fromBufferGeometry } = await MESH_CODE.geometry();
      return afterParse(await parsePhase(1, () => fromBufferGeometry(source as THREE.BufferGeometry, build)), signal);
    }
    case 'bytes': {
      const bytes = isArrayBuffer(source) ? source : copyView(source as ArrayBufferView);
      const { parseMeshBytes } = await MESH_CODE.bytes();
      return afterParse(
        await parsePhase(bytes.byteLength, () => parseMeshBytes(bytes, formatContext(options), build)),
        signal,
      );
    }
    case 'files': {
      const { loadMeshFiles } = await MESH_CODE.files();
      return afterParse(
        await loadMeshFiles(source as ArrayLike<unknown>, formatContext(options), build, parsePhase, onProgress),
        signal,
      );
    }
    case 'blob': {
      const blob = source as Blob;
      const name = typeof File !== 'undefined' && blob instanceof File ? blob.name : undefined;
      const bytes = await abortable(blob.arrayBuffer(), signal, name ?? 'the file');
      onProgress?.({ phase: 'download', loaded: bytes.byteLength, total: bytes.byteLength });
      throwIfAborted(signal);
      const context = name ? { ...formatContext(options), name } : formatContext(options);
      const { parseMeshBytes } = await MESH_CODE.bytes();
      return afterParse(await parsePhase(bytes.byteLength, () => parseMeshBytes(bytes, context, build)), signal);
    }
    case 'course': {
      const { parseCourseMesh } = await MESH_CODE.course();
      return afterParse(await parsePhase(1, () => parseCourseMesh(source as CourseMesh, build)), signal);
    }
    case 'none':
      throw new MeshError(
        'MESH_FORMAT',
        `loadMesh cannot read ${source === null ? 'null' : typeof source}; pass a primitive name, a URL, a File (or several), a Blob, an ArrayBuffer, a course mesh object or a BufferGeometry.`,
      );
  }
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
    const onAbort = (): void =>
      reject(new MeshError('MESH_ABORTED', `Reading ${what} was aborted.`, { cause: signal.reason }));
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
