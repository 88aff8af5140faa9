import { useEffect, useLayoutEffect, useRef, useState } from 'react';
import { disposeNormalizedMesh, type ShadingStore } from '../store/createShadingStore';
import { loadMesh, type LoadMeshOptions, type MeshSource } from '../mesh/loadMesh';
import { MeshError } from '../mesh/MeshError';

/** How far a load has come: bytes downloaded, then parsing. */
export interface MeshProgress {
  phase: 'download' | 'parse';
  loaded: number;
  total?: number;
}

/** Where the instance's mesh stands: still coming, shown, or refused with an error. */
export type MeshStatus = { state: 'loading'; progress?: MeshProgress } | { state: 'ready' } | { state: 'error'; error: Error };

/**
 * Loads `source` into one geometry (with `options`, which must be the same object until one of them changes) for all viewports of the instance and puts it, normalised, into the store.
 * A newer `source` cancels the load in flight (the last one wins); the previous geometry stays on screen until the
 * new one is ready and is disposed once, by this hook, when replaced or on unmount.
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

  // Marks the picture stale in the same commit as the prop change, before any frame can report it as current.
  useLayoutEffect(() => {
    store.change({ meshPending: true });
  }, [source, options, store]);

  // A layout effect, so the load starts before the first paint: a geometry given as such is ready a frame sooner.
  useLayoutEffect(() => {
    const controller = new AbortController();
    setStatus((s) => (s.state === 'loading' && !s.progress ? s : { state: 'loading' }));
    if (source === undefined || source === null) {
      const error = new MeshError('MESH_EMPTY', 'No mesh given: pass a URL, a course-JSON object or a THREE.BufferGeometry as the `mesh` prop');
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
        if (pending && !controller.signal.aborted) setStatus((s) => (s.state === 'loading' ? { state: 'loading', progress: pending ?? undefined } : s));
      });
    };
    loadMesh(source, { ...options, signal: controller.signal, onProgress }).then(
      (geometry) => {
        if (controller.signal.aborted) {
          geometry.dispose();
          return;
        }
        geometry.computeBoundingSphere();
        const sphere = geometry.boundingSphere;
        if (!sphere || !(sphere.radius > 0) || !Number.isFinite(sphere.radius)) {
          geometry.dispose();
          const error = new MeshError('MESH_EMPTY', 'The mesh has no extent: all its vertices are at one point');
          setStatus({ state: 'error', error });
          onErrorRef.current(error);
          return;
        }
        const previous = store.getState().mesh;
        store.change({ mesh: { geometry, center: sphere.center.clone(), scale: 1 / sphere.radius }, meshPending: false });
        if (previous) disposeNormalizedMesh(previous);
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
      cancelAnimationFrame(frame);
    };
  }, [source, options, store]);

  // The geometry belongs to this instance: free it, in every canvas at once, when the instance goes away.
  useEffect(
    () => () => {
      const { mesh } = store.getState();
      if (mesh) disposeNormalizedMesh(mesh);
    },
    [store],
  );

  return status;
}
