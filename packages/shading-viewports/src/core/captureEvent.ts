/**
 * The DOM event a viewport's canvas answers by drawing its picture again at its own resolution and handing it back
 * in `detail.result` (an error's message as a string when it cannot), within the same dispatch: how
 * `readViewportPixels` reads exactly the pixels the canvas holds, whatever its CSS size and device pixel ratio.
 */
export const CAPTURE_EVENT = 'shading-viewports:capture';

/** The `detail` of a capture event: RGBA, 8 bits a channel, the top row first. */
export interface CaptureRequest {
  result?: { width: number; height: number; data: Uint8ClampedArray } | string;
}
