import { useCallback, useEffect, useSyncExternalStore } from 'react';
import { isPointCloud, pointCloudError } from '../mesh/modes/isPointCloud';
import { hasVertexColors, noColorsError } from '../mesh/modes/vertexColors';
import type { MeshError } from '../mesh/MeshError';
import type { ShadingState, ShadingStore } from '../store/createShadingStore';

/**
 * What the current mode cannot draw of the mesh, as a string that stays equal while the reason does: `'points:<n>'`
 * for a point cloud of n points outside points mode (triangles, lines and colours need faces), `'colors'` for a mesh
 * without vertex colours in colours mode, or `''`.
 */
function undrawable(state: ShadingState): string {
  const geometry = state.mesh?.geometry;
  if (!geometry) return '';
  if (state.mode !== 'points' && isPointCloud(geometry)) return `points:${geometry.getAttribute('position').count}`;
  if (state.mode === 'colors' && !hasVertexColors(geometry)) return 'colors';
  return '';
}

function errorOf(reason: string): MeshError | null {
  if (reason === '') return null;
  if (reason === 'colors') return noColorsError('The mesh');
  return pointCloudError('The mesh', Number(reason.slice('points:'.length)));
}

/**
 * A mesh the current mode (from the props or the panel) cannot draw: a point cloud (a file without faces) shows only
 * in points mode, and colours mode needs vertex colours. This is the error to show in the instance's box, reported
 * to `onError` once each time it appears.
 */
export function useModeCheck(store: ShadingStore, onError: (error: Error) => void): MeshError | null {
  const current = useCallback(() => undrawable(store.getState()), [store]);
  const reason = useSyncExternalStore(store.subscribe, current, () => '');
  // Once per appearance (the reason holds the count; `onError` is the component's stable reporter).
  useEffect(() => {
    const error = errorOf(reason);
    if (error) onError(error);
  }, [reason, onError]);
  return errorOf(reason);
}
