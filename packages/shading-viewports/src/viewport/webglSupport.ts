import { WebGLUnavailableError } from './WebGLUnavailableError';

// Part of the main chunk: a figure knows before it loads the renderer whether there is a GPU renderer to load.
let failure: WebGLUnavailableError | null | undefined;
const listeners = new Set<() => void>();

/**
 * Whether the page can have a WebGL 2 context, asked once per page of a throwaway canvas (its context released at once,
 * so it takes none of the page's live contexts); null when it can. A renderer that fails later (a context lost for
 * good, a creation that throws) turns it into an error too, for every figure at once.
 */
export function webglFailure(): WebGLUnavailableError | null {
  if (failure === undefined) {
    let context: WebGL2RenderingContext | null = null;
    try {
      context = typeof document === 'undefined' ? null : document.createElement('canvas').getContext('webgl2');
    } catch {
      context = null;
    }
    context?.getExtension('WEBGL_lose_context')?.loseContext();
    failure = context || typeof document === 'undefined' ? null : new WebGLUnavailableError('no-context');
  }
  return failure;
}

/** Records that the GPU renderer cannot draw any more: every figure switches to drawing on the CPU. */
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
