import type { WebGLUnavailableError } from './WebGLUnavailableError';

// Part of the main chunk, and small: the failure itself is found by the renderer's chunk, when a context cannot be made
// (no WebGL, or none left after a loss), so a page with WebGL loads nothing more for it and makes no extra context.
let failure: WebGLUnavailableError | null = null;
const listeners = new Set<() => void>();

/** Why the page's GPU renderer cannot draw (no WebGL 2, or a context lost for good); null while it can, or before it knows. */
export function webglFailure(): WebGLUnavailableError | null {
  return failure;
}

/** Records that the GPU renderer cannot draw: every figure of the page switches to drawing on the CPU. */
export function reportWebGLFailure(error: WebGLUnavailableError): void {
  if (failure) return;
  failure = error;
  for (const listener of listeners) listener();
}

/** Calls `listener` when the GPU renderer fails; returns the function that stops it. */
export function subscribeWebGLFailure(listener: () => void): () => void {
  listeners.add(listener);
  return () => listeners.delete(listener);
}
