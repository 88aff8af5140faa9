// The one way both pages say "this frame is on the canvases": a root's `data-ready` turning "true", after which one
// pixel is read back from every canvas. readPixels (a WebGL canvas), getImageData (a 2D canvas fed by drawImage) and
// a one-pixel drawImage of a canvas showing a transferred bitmap into a 2D canvas, read with getImageData, wait for the
// GPU (here SwiftShader) to finish the frame, so the time measured is the whole frame, not just the time to issue its
// commands.

import { canvasContext, firstLiveWebGLContext, lastFrameCallbackStart } from './instrumentWebGL';

/** What a finished frame returns: its time and the centre pixel (RGBA) of each canvas. */
export interface SyncedFrame {
  /** From the change to the last canvas read back. */
  ms: number;
  /** Of which: from the change to the start of the animation frame that drew (0 when drawn without one). */
  waitMs: number;
  /** Of which: reading the pixels back, i.e. waiting for the GPU to finish what the frame issued. */
  readMs: number;
  pixels: number[][];
}

/**
 * The centre pixel (RGBA) of one canvas, or null when it has no context: a WebGL canvas is read with readPixels (which
 * waits for its GPU work), a 2D canvas (a viewport that receives its frame from a shared WebGL context by drawImage)
 * with getImageData, a `bitmaprenderer` canvas (a viewport that receives transferred frames) by drawing its pixel into
 * a 1×1 2D canvas. All read the same pixel: row h/2 counted from the bottom.
 */
export function readPixel(
  canvas: HTMLCanvasElement,
  x = canvas.width >> 1,
  yFromBottom = canvas.height >> 1,
): number[] | null {
  const entry = canvasContext(canvas);
  if (!entry) return null;
  if (entry.kind === 'webgl') {
    const gl = entry.context;
    const out = new Uint8Array(4);
    gl.readPixels(x, yFromBottom, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return Array.from(out);
  }
  if (entry.kind === '2d') return Array.from(entry.context.getImageData(x, canvas.height - 1 - yFromBottom, 1, 1).data);
  if (entry.kind === 'bitmap' && canvas instanceof HTMLCanvasElement) {
    const probe = pixelProbe();
    probe.clearRect(0, 0, 1, 1);
    probe.drawImage(canvas, x, canvas.height - 1 - yFromBottom, 1, 1, 0, 0, 1, 1);
    return Array.from(probe.getImageData(0, 0, 1, 1).data);
  }
  return null;
}

let probeContext: CanvasRenderingContext2D | null = null;
/** A 1×1 2D canvas kept on the CPU (willReadFrequently), into which a bitmap canvas's pixel is drawn to be read. */
function pixelProbe(): CanvasRenderingContext2D {
  if (!probeContext) {
    const probe = document.createElement('canvas');
    probe.width = 1;
    probe.height = 1;
    probeContext = probe.getContext('2d', { willReadFrequently: true });
    if (!probeContext) throw new Error('no 2D context for the pixel probe');
  }
  return probeContext;
}

/** Reads the centre pixel of every canvas under `host` that has a context; each read waits for that canvas's frame. */
export function readCentres(host: Element): number[][] {
  const pixels: number[][] = [];
  for (const canvas of Array.from(host.querySelectorAll('canvas'))) {
    const pixel = readPixel(canvas);
    if (pixel) pixels.push(pixel);
  }
  return pixels;
}

/**
 * Resolves when an element under `host` gets `data-ready="true"` and every canvas has been read back, with the time
 * since `start`. Observe before triggering the change. The observer runs as a microtask right after the task that
 * set the attribute (the animation frame that drew), before the browser presents and clears the drawing buffers.
 */
export function whenReadyAndDrawn(host: Element, start: number, timeoutMs = 120_000): Promise<SyncedFrame> {
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => {
      observer.disconnect();
      reject(new Error(`no data-ready="true" within ${timeoutMs} ms`));
    }, timeoutMs);
    const observer = new MutationObserver((records) => {
      if (!records.some((r) => (r.target as Element).getAttribute('data-ready') === 'true')) return;
      observer.disconnect();
      clearTimeout(timer);
      const frameStart = lastFrameCallbackStart();
      const readStart = performance.now();
      const pixels = readCentres(host);
      const end = performance.now();
      resolve({
        ms: end - start,
        waitMs: frameStart > start ? frameStart - start : 0,
        readMs: end - readStart,
        pixels,
      });
    });
    observer.observe(host, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
  });
}

/**
 * The context attributes of the first WebGL canvas under `host`, or else of the page's first live WebGL context (a
 * shared context whose canvas is not under `host`); the runner checks both pages asked for the same.
 */
export function contextAttributesOf(host: Element): WebGLContextAttributes | null {
  for (const canvas of Array.from(host.querySelectorAll('canvas'))) {
    const entry = canvasContext(canvas);
    if (entry?.kind === 'webgl') return entry.context.getContextAttributes();
  }
  return firstLiveWebGLContext()?.getContextAttributes() ?? null;
}
