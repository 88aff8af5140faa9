import { useCallback, useEffect, useSyncExternalStore } from 'react';
import { isPointCloud, pointCloudError } from '../mesh/modes/isPointCloud';
import type { MeshError } from '../mesh/MeshError';
import type { ShadingState, ShadingStore } from '../store/createShadingStore';

/** The point count of a point cloud the current mode cannot draw (triangles and lines need faces), or 0. */
function undrawableCloud(state: ShadingState): number {
  const geometry = state.mesh?.geometry;
  if (!geometry || state.mode === 'points' || !isPointCloud(geometry)) return 0;
  return geometry.getAttribute('position').count;
}

/**
 * A point cloud (a file without faces) shows only in points mode: in any other mode, from the props or the panel,
 * this is the error to show in the instance's box, reported to `onError` once each time it appears.
 */
export function usePointCloudCheck(store: ShadingStore, onError: (error: Error) => void): MeshError | null {
  const current = useCallback(() => undrawableCloud(store.getState()), [store]);
  const points = useSyncExternalStore(store.subscribe, current, () => 0);
  const error = points > 0 ? pointCloudError('The mesh', points) : null;
  // Once per appearance (the message holds the count; `onError` is the component's stable reporter).
  useEffect(() => {
    if (points > 0) onError(pointCloudError('The mesh', points));
  }, [points, onError]);
  return error;
}
