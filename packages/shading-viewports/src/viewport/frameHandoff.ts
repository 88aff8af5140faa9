import { WebGLRenderTarget, type Camera, type Scene, type WebGLRenderer } from 'three';
import type { ViewTarget } from './ViewTarget';

/**
 * How a frame of the page's shared renderer gets to the canvas a viewport shows. The shared context (pageContext.ts)
 * is on a canvas element outside the document, made without antialiasing; a view is drawn in its bottom-left
 * `width` × `height` pixels, which are copied into the viewport's 2D canvas (drawImage) in the same task. A view that
 * asks for antialiasing is drawn into a multisampled render target (4 samples) first, whose resolved picture is blitted
 * into those pixels. bench/README.md (the figure hand-off) measures the copy against a WebGL canvas per view.
 */

/** The shared context's canvas. */
export type SharedCanvas = HTMLCanvasElement;

// The multisampled render target of each renderer's antialiased views, grown to the largest drawn.
const multisampled = new WeakMap<WebGLRenderer, WebGLRenderTarget>();

/** Releases `gl`'s multisampled render target (with its context, or when the large views have left). */
export function releaseMultisampled(gl: WebGLRenderer): void {
  multisampled.get(gl)?.dispose();
  multisampled.delete(gl);
}

/**
 * Draws `scene` for `target` and copies the frame to the target's canvas in the same task (the shared drawing buffer
 * is not preserved between frames); with `antialias`, through a multisampled render target.
 */
export function drawView(
  gl: WebGLRenderer,
  scene: Scene,
  camera: Camera,
  target: ViewTarget,
  antialias: boolean,
): void {
  const { width, height } = target;
  const shared = gl.domElement;
  if (shared.width < width || shared.height < height)
    gl.setSize(Math.max(shared.width, width), Math.max(shared.height, height), false);
  gl.setViewport(0, 0, width, height);
  gl.setScissor(0, 0, width, height);
  if (antialias) drawMultisampled(gl, scene, camera, width, height);
  else gl.render(scene, camera);
  const context = target.canvas.getContext('2d');
  if (!context) return;
  context.globalCompositeOperation = 'copy';
  context.drawImage(shared, 0, shared.height - height, width, height, 0, 0, width, height);
}

/**
 * Draws into the renderer's multisampled render target (three resolves it at the end of the draw) and blits the
 * resolved `width` × `height` pixels into the bottom-left of the context's own picture, through three's state cache.
 */
function drawMultisampled(gl: WebGLRenderer, scene: Scene, camera: Camera, width: number, height: number): void {
  let rt = multisampled.get(gl);
  if (!rt) {
    rt = new WebGLRenderTarget(width, height, { samples: 4 });
    multisampled.set(gl, rt);
  } else if (rt.width < width || rt.height < height) rt.setSize(Math.max(rt.width, width), Math.max(rt.height, height));
  rt.viewport.set(0, 0, width, height);
  rt.scissor.set(0, 0, width, height);
  rt.scissorTest = true;
  const previous = gl.getRenderTarget();
  gl.setRenderTarget(rt);
  gl.render(scene, camera);
  gl.setRenderTarget(previous);
  const context = gl.getContext() as WebGL2RenderingContext;
  const resolved = (gl.properties.get(rt) as { __webglFramebuffer?: WebGLFramebuffer }).__webglFramebuffer ?? null;
  gl.state.bindFramebuffer(context.READ_FRAMEBUFFER, resolved);
  gl.state.bindFramebuffer(context.DRAW_FRAMEBUFFER, null);
  context.blitFramebuffer(0, 0, width, height, 0, 0, width, height, context.COLOR_BUFFER_BIT, context.NEAREST);
  gl.state.bindFramebuffer(context.READ_FRAMEBUFFER, null);
}
