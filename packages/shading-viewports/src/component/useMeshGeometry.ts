import { useEffect, useLayoutEffect, useRef, useState } from 'react';
import type { NormalizedMesh, ShadingStore } from '../store/createShadingStore';
import { holdMesh, sharedMeshKey, type MeshHold } from '../cache/sharedMeshes';
import type { MeshProgress } from '../mesh/MeshProgress';
import { loadMesh } from '../mesh/loadMesh';
import type { LoadMeshOptions } from '../mesh/LoadMeshOptions';
import type { MeshSource } from '../mesh/MeshSource';
import { MeshError } from '../mesh/MeshError';
import type { BufferGeometry } from 'three';

/** Where the instance's mesh stands: still coming, shown, or refused with an error. */
export type MeshStatus =
  { state: 'loading'; progress?: MeshProgress } | { state: 'ready' } | { state: 'error'; error: Error };

/** The mesh centred and scaled to the unit sphere; a mesh without extent is refused. */
function normalize(geometry: BufferGeometry): NormalizedMesh {
  geometry.computeBoundingSphere();
  const sphere = geometry.boundingSphere;
  if (!sphere || !(sphere.radius > 0) || !Number.isFinite(sphere.radius)) {
    geometry.dispose();
    throw new MeshError('MESH_EMPTY', 'The mesh has no extent: all its vertices are at one point');
  }
  return { geometry, center: sphere.center.clone(), scale: 1 / sphere.radius };
}

/**
 * Loads `source` into one geometry (with `options`, which must be the same object until one of them changes) for all
 * viewports of the instance and puts it, normalised, into the store; a source named by a string is loaded once per
 * page for every instance that shows it (cache/sharedMeshes.ts). A newer `source` cancels the load in flight (the last one
 * wins); the previous geometry stays on screen until the new one is ready and is released when replaced or on unmount.
 */
export function useMeshGeometry(
  source: MeshSource | undefined,
  store: ShadingStore,
  options: Omit<LoadMeshOptions, 'signal'>,
  onError: (error: Error) => void,
): MeshStatus {
  const [status, setStatus] = useState<MeshStatus>({ state: 'loading' });
  const onErrorRef = useRef(onError);
  onErrorRef.current = onError;
  // The hold on the mesh in the store, released when another replaces it or the instance unmounts.
  const held = useRef<MeshHold | null>(null);

  // Marks the picture stale in the same commit as the prop change, before any frame can report it as current.
  useLayoutEffect(() => {
    store.change({ meshPending: true });
  }, [source, options, store]);

  // A layout effect, so the load starts before the first paint: a geometry given as such is ready a frame sooner.
  useLayoutEffect(() => {
    const controller = new AbortController();
    setStatus((s) => (s.state === 'loading' && !s.progress ? s : { state: 'loading' }));
    if (source === undefined || source === null) {
      const error = new MeshError(
        'MESH_EMPTY',
        'No mesh given: pass a URL, a course-JSON object or a THREE.BufferGeometry as the `mesh` prop',
      );
      setStatus({ state: 'error', error });
      onErrorRef.current(error);
      return;
    }
    // Progress reaches React at most once per animation frame, so a fast download does not flood it with renders.
    let pending: MeshProgress | null = null;
    let frame = 0;
    const onProgress = (progress: MeshProgress) => {
      pending = { ...progress };
      if (frame) return;
      frame = requestAnimationFrame(() => {
        frame = 0;
        if (pending && !controller.signal.aborted)
          setStatus((s) => (s.state === 'loading' ? { state: 'loading', progress: pending ?? undefined } : s));
      });
    };
    const load = (signal: AbortSignal, progress: (p: MeshProgress) => void) =>
      loadMesh(source, { ...options, signal, onProgress: progress }).then(normalize);
    const hold = holdMesh(typeof source === 'string' ? sharedMeshKey(source, options) : null, load, onProgress);
    let shown = false;
    hold.mesh.then(
      (mesh) => {
        if (controller.signal.aborted) return;
        shown = true;
        const previous = held.current;
        held.current = hold;
        store.change({ mesh, meshPending: false });
        previous?.release();
        setStatus({ state: 'ready' });
      },
      (reason: unknown) => {
        if (controller.signal.aborted) return;
        const error = reason instanceof Error ? reason : new Error(String(reason));
        setStatus({ state: 'error', error });
        onErrorRef.current(error);
      },
    );
    return () => {
      controller.abort();
      if (!shown) hold.release();
      cancelAnimationFrame(frame);
    };
  }, [source, options, store]);

  // The mesh is released when the instance goes away: freed when no other instance on the page shows it.
  useEffect(
    () => () => {
      held.current?.release();
      held.current = null;
    },
    [store],
  );

  return status;
}
