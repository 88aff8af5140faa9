import { disposeNormalizedMesh, type NormalizedMesh } from '../store/createShadingStore';
import type { MeshProgress } from '../mesh/MeshProgress';

/** A mesh being loaded, or loaded, for one or more instances: released by each, freed when the last lets go. */
export interface MeshHold {
  mesh: Promise<NormalizedMesh>;
  release(): void;
}

type Load = (signal: AbortSignal, onProgress: (progress: MeshProgress) => void) => Promise<NormalizedMesh>;

interface Entry {
  users: number;
  controller: AbortController;
  mesh: Promise<NormalizedMesh>;
  listeners: Set<(progress: MeshProgress) => void>;
}

// Meshes named by a string (a built-in name or a URL), with the same load options, are loaded once per page and shown
// by every instance that asks for them: one geometry, so one upload to the shared renderer.
const shared = new Map<string, Entry>();

/**
 * Holds the mesh `key` names, loading it with `load` unless another instance holds it already; `key` null loads a
 * mesh of this caller's own (an object, a file). Each hold is released once: the mesh is disposed (its GPU buffers
 * freed) with the last release, and its load aborted if it has not finished.
 */
export function holdMesh(key: string | null, load: Load, onProgress: (progress: MeshProgress) => void): MeshHold {
  let entry = key === null ? undefined : shared.get(key);
  if (!entry) {
    const controller = new AbortController();
    const listeners = new Set<(progress: MeshProgress) => void>();
    const mesh = load(controller.signal, (progress) => {
      for (const listener of listeners) listener(progress);
    });
    const made: Entry = { users: 0, controller, mesh, listeners };
    entry = made;
    if (key !== null) {
      shared.set(key, made);
      // A failed load is not kept: the next instance that asks tries again.
      mesh.catch(() => shared.get(key) === made && shared.delete(key));
    }
  }
  const held = entry;
  held.users++;
  held.listeners.add(onProgress);
  let released = false;
  return {
    mesh: held.mesh,
    release() {
      if (released) return;
      released = true;
      held.listeners.delete(onProgress);
      if (--held.users > 0) return;
      if (key !== null && shared.get(key) === held) shared.delete(key);
      held.controller.abort();
      held.mesh.then(disposeNormalizedMesh, () => undefined);
    },
  };
}

/** The page-wide key of a mesh source given as a string with these load options: the URL it names, resolved. */
export function sharedMeshKey(source: string, options: object): string {
  let url = source;
  try {
    url = new URL(source, typeof document === 'undefined' ? undefined : document.baseURI).href;
  } catch {
    // Not a URL: a built-in name, kept as written.
  }
  return `${url}\n${JSON.stringify(options)}`;
}
