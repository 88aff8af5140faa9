import type { Camera, Scene, WebGLRenderer } from 'three';
import type { ViewTarget } from './ViewTarget';

/**
 * How a frame of the page's shared renderer gets to the canvas a viewport shows. Where the browser can, the shared
 * context's canvas is an OffscreenCanvas drawn at the view's size, whose picture is handed whole to the viewport's
 * canvas (transferToImageBitmap into a `bitmaprenderer` context: no copy); elsewhere a canvas element outside the
 * document, whose bottom-left corner is copied into the viewport's 2D canvas (drawImage). bench/README.md (the figure
 * hand-off) measures both against a WebGL canvas per view.
 */

/** The shared context's canvas: an OffscreenCanvas whose frames are transferred, or a canvas whose frames are copied. */
export type SharedCanvas = HTMLCanvasElement | OffscreenCanvas;

const TRANSFERS =
  typeof OffscreenCanvas === 'function' &&
  typeof OffscreenCanvas.prototype.transferToImageBitmap === 'function' &&
  typeof ImageBitmapRenderingContext === 'function';
let pageHasWebGL: boolean | null = null;
// Set when an OffscreenCanvas could not make a WebGL context where a canvas element may (WebGL on OffscreenCanvas
// came later than OffscreenCanvas in some browsers): from then on the page copies its frames.
let transferFailed = false;

/**
 * Whether the page may use WebGL, asked once of a canvas element: an OffscreenCanvas can make a context where the
 * browser has turned WebGL off for pages (Chromium's --disable-3d-apis and its Disable3DAPIs policy block only the
 * element's), and such a page draws on the CPU. The probe's context is lost at once, so it never counts as a live one.
 */
function webglAllowed(): boolean {
  if (pageHasWebGL === null) {
    const probe = document.createElement('canvas');
    probe.width = 1;
    probe.height = 1;
    const gl = probe.getContext('webgl2', { antialias: false, depth: false, stencil: false });
    pageHasWebGL = gl !== null;
    gl?.getExtension('WEBGL_lose_context')?.loseContext();
  }
  return pageHasWebGL;
}

/** Whether the next shared context is to draw on an OffscreenCanvas and transfer its frames. */
export function transfersFrames(): boolean {
  return TRANSFERS && !transferFailed && webglAllowed();
}

/** An OffscreenCanvas could not make a context: the page's contexts copy their frames from now on. */
export function stopTransfers(): void {
  transferFailed = true;
}

/**
 * Draws `scene` for `target` and hands the frame to the target's canvas in the same task (the shared drawing buffer is
 * not preserved between frames): an OffscreenCanvas is drawn at the target's size and its picture transferred whole;
 * a canvas element is drawn in its bottom-left `target.width` × `target.height` pixels, which are copied.
 */
export function drawView(gl: WebGLRenderer, scene: Scene, camera: Camera, target: ViewTarget): void {
  const { width, height } = target;
  const shared = gl.domElement as SharedCanvas;
  if (!(shared instanceof HTMLCanvasElement)) {
    if (shared.width !== width || shared.height !== height) gl.setSize(width, height, false);
    gl.setViewport(0, 0, width, height);
    gl.setScissor(0, 0, width, height);
    gl.render(scene, camera);
    const bitmap = shared.transferToImageBitmap();
    const context = target.canvas.getContext('bitmaprenderer');
    if (context) context.transferFromImageBitmap(bitmap);
    else bitmap.close();
    return;
  }
  if (shared.width < width || shared.height < height)
    gl.setSize(Math.max(shared.width, width), Math.max(shared.height, height), false);
  gl.setViewport(0, 0, width, height);
  gl.setScissor(0, 0, width, height);
  gl.render(scene, camera);
  const context = target.canvas.getContext('2d');
  if (!context) return;
  context.globalCompositeOperation = 'copy';
  context.drawImage(shared, 0, shared.height - height, width, height, 0, 0, width, height);
}
