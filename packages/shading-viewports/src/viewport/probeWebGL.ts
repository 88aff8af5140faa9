import { reportWebGLFailure, webglFailure } from './webglSupport';
import { WebGLUnavailableError } from './WebGLUnavailableError';

let probed = false;

/**
 * Asks once per page whether it can have a WebGL 2 context, of a throwaway canvas whose context is released at once (so
 * it takes none of the page's live contexts); without one, every figure draws on the CPU. Returns whether the GPU
 * renderer can draw.
 */
export function probeWebGL(): boolean {
  if (!probed) {
    probed = true;
    let context: WebGL2RenderingContext | null = null;
    try {
      context = document.createElement('canvas').getContext('webgl2');
    } catch {
      context = null;
    }
    if (context) context.getExtension('WEBGL_lose_context')?.loseContext();
    else reportWebGLFailure(new WebGLUnavailableError('no-context'));
  }
  return webglFailure() === null;
}
