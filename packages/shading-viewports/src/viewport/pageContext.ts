/**
 * The page's one WebGL2 context, on a canvas element outside the document: the shared renderer draws every viewport
 * with it, the lab compiles the students' programs in it (their active names and warnings), and whether it could be
 * made says whether the page may use WebGL at all (Chromium's --disable-3d-apis and its Disable3DAPIs policy block a
 * canvas element's WebGL, and such a page draws on the CPU). It is made without antialiasing: a view that asks for
 * antialiasing draws into a multisampled render target, resolved into the context's picture (frameHandoff.ts). A
 * context that is lost (released with the last view, or by the driver) is replaced by a new one when next asked for.
 */

/** What three's WebGLRenderer would ask for (r3f's defaults: alpha, a high-performance GPU), without antialiasing. */
const ATTRIBUTES: WebGLContextAttributes = {
  alpha: true,
  depth: true,
  stencil: false,
  antialias: false,
  premultipliedAlpha: true,
  preserveDrawingBuffer: false,
  powerPreference: 'high-performance',
  failIfMajorPerformanceCaveat: false,
};

let current: { canvas: HTMLCanvasElement; gl: WebGL2RenderingContext } | null | undefined;

/**
 * The page's context and its canvas, made on first use (null without a document, without WebGL2, or where the page
 * may not use WebGL: then it is not asked again).
 */
export function pageContext(): { canvas: HTMLCanvasElement; gl: WebGL2RenderingContext } | null {
  if (current === null) return null;
  if (current && !current.gl.isContextLost()) return current;
  if (typeof document === 'undefined') return (current = null);
  const canvas = document.createElement('canvas');
  const gl = canvas.getContext('webgl2', ATTRIBUTES);
  current = gl ? { canvas, gl } : null;
  return current;
}
