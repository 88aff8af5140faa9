import { CAPTURE_EVENT, type CaptureRequest } from '../core/captureEvent';
import type { ShadingStore, ViewportCapture } from '../store/createShadingStore';

/**
 * Makes `capture` the answer of the viewport's canvas to capture events (readViewportPixels: its picture at its own
 * resolution) and the store's export of `slot` (toPNG); returns the function that stops both. Shared by the GPU scene
 * and the CPU view, which draw the picture differently.
 */
export function answerCaptures(
  canvas: HTMLCanvasElement,
  store: ShadingStore,
  slot: number,
  capture: ViewportCapture,
): () => void {
  const answer = (event: Event) => {
    const request = (event as CustomEvent<CaptureRequest>).detail;
    try {
      const { width, height, data } = capture(1);
      request.result = { width, height, data };
    } catch (error) {
      request.result = (error as Error).message;
    }
  };
  canvas.addEventListener(CAPTURE_EVENT, answer);
  const unregister = store.registerCapture(slot, capture);
  return () => {
    canvas.removeEventListener(CAPTURE_EVENT, answer);
    unregister();
  };
}
