import type * as THREE from 'three';
import { MeshError } from './MeshError';
import type { LoadMeshOptions } from './LoadMeshOptions';
import { CODE_FOR_KIND, MESH_CODE } from './source/meshCode';
import type { MeshSource } from './MeshSource';
import { sourceKind } from './source/sourceKind';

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
