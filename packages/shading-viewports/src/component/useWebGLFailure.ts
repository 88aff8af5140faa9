import { useEffect, useSyncExternalStore } from 'react';
import { subscribeWebGLFailure, webglFailure } from '../viewport/webglSupport';
import type { WebGLUnavailableError } from '../viewport/WebGLUnavailableError';

/**
 * Whether the page's GPU renderer cannot draw (no WebGL 2, or a context lost for good): the error, reported once to
 * `onError` (the element's `error` event), or null while the GPU draws. Every figure of the page follows it.
 */
export function useWebGLFailure(reportError: (error: Error) => void): WebGLUnavailableError | null {
  const failure = useSyncExternalStore(subscribeWebGLFailure, webglFailure, webglFailure);
  useEffect(() => {
    if (failure) reportError(failure);
  }, [failure, reportError]);
  return failure;
}
