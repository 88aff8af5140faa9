// The one way both pages say "this frame is on the canvases": a root's `data-ready` turning "true", after which one
// pixel is read back from every canvas. readPixels waits for the GPU (here SwiftShader) to finish the frame, so the
// time measured is the whole frame, not just the time to issue its commands.

import { lastFrameCallbackStart } from './instrumentWebGL';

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

/** The WebGL2 context a canvas already has (getContext returns the existing one). */
function contextOf(canvas: HTMLCanvasElement): WebGL2RenderingContext | null {
  return canvas.getContext('webgl2');
}

/** Reads the centre pixel of every canvas under `host`; each read waits for that context's frame to finish. */
export function readCentres(host: Element): number[][] {
  const pixels: number[][] = [];
  for (const canvas of Array.from(host.querySelectorAll('canvas'))) {
    const gl = contextOf(canvas);
    if (!gl) continue;
    const out = new Uint8Array(4);
    gl.readPixels(gl.drawingBufferWidth >> 1, gl.drawingBufferHeight >> 1, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
    pixels.push(Array.from(out));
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
      resolve({ ms: end - start, waitMs: frameStart > start ? frameStart - start : 0, readMs: end - readStart, pixels });
    });
    observer.observe(host, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
  });
}

/** The context attributes of the first canvas under `host` (the runner checks both pages asked for the same). */
export function contextAttributesOf(host: Element): WebGLContextAttributes | null {
  const canvas = host.querySelector('canvas');
  return canvas?.getContext('webgl2')?.getContextAttributes() ?? null;
}
