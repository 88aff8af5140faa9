import type * as THREE from 'three';
import { isPrimitiveName } from '../primitives/primitives';

/**
 * What kind of mesh source a value is, in the order loadMesh tries them: a built-in name, a word that is neither a
 * name nor a URL, a URL, a geometry, bytes, several files, one file or blob, a course mesh object, or nothing it reads.
 */
export type SourceKind = 'primitive' | 'word' | 'url' | 'geometry' | 'bytes' | 'files' | 'blob' | 'course' | 'none';

/** The kind of `source`, which says what code reads it (mesh/source/meshCode.ts). */
export function sourceKind(source: unknown): SourceKind {
  if (typeof source === 'string') {
    if (isPrimitiveName(source)) return 'primitive';
    return !source.includes('/') && !source.includes('.') ? 'word' : 'url';
  }
  if (isBufferGeometry(source)) return 'geometry';
  if (isArrayBuffer(source) || ArrayBuffer.isView(source)) return 'bytes';
  if (Array.isArray(source) || (typeof FileList !== 'undefined' && source instanceof FileList)) return 'files';
  if (typeof Blob !== 'undefined' && source instanceof Blob) return 'blob';
  if (typeof source === 'object' && source !== null) return 'course';
  return 'none';
}

/** True for a THREE.BufferGeometry. */
export function isBufferGeometry(value: unknown): value is THREE.BufferGeometry {
  // Duck-typed: a second copy of three in the app would fail an instanceof check.
  return (
    typeof value === 'object' && value !== null && (value as { isBufferGeometry?: unknown }).isBufferGeometry === true
  );
}

/** True for an ArrayBuffer. */
export function isArrayBuffer(value: unknown): value is ArrayBuffer {
  // The tag also matches buffers from another realm (an iframe, a worker's transfer), which fail instanceof.
  return value instanceof ArrayBuffer || Object.prototype.toString.call(value) === '[object ArrayBuffer]';
}
