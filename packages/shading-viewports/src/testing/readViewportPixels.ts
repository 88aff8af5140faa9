import type { ShadingModel } from '../models/shadingModels';
import { CAPTURE_EVENT, type CaptureRequest } from '../core/captureEvent';
import type { RgbaImage } from '../grading/RgbaImage';
import { DEFAULT_SELECTOR, type PageLike } from './PageLike';
import { waitForShadingReady } from './waitForShadingReady';

/** What the page hands back: the picture's size and its RGBA bytes in base64, or why there is none. */
type Transferred = { width: number; height: number; base64: string } | { error: string };

function fromBase64(base64: string): Uint8Array {
  const binary = atob(base64);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

/**
 * The picture of one viewport exactly as its canvas holds it: waits for `data-ready`, then asks the `model`
 * viewport's canvas (the first one inside `selector`) to draw its current frame again at its own resolution and
 * reads it back: `{ width, height, data }`, RGBA, top row first, one pixel per canvas pixel at any CSS size and
 * device pixel ratio. Nothing drawn over the canvas (the label, an error message) is in it.
 */
export async function readViewportPixels(
  page: PageLike,
  model: ShadingModel,
  selector: string = DEFAULT_SELECTOR,
): Promise<RgbaImage> {
  await waitForShadingReady(page, selector);
  const picture = await page.evaluate<Transferred, { query: string; event: string }>(
    ({ query, event }) => {
      const canvas = document.querySelector(query);
      if (!canvas) return { error: `no canvas at ${query}` };
      const request: CaptureRequest = {};
      canvas.dispatchEvent(new CustomEvent(event, { detail: request }));
      const result = request.result;
      if (result === undefined)
        return { error: `the canvas at ${query} did not answer (is it a shading-viewports canvas?)` };
      if (typeof result === 'string') return { error: result };
      const { width, height, data } = result;
      let binary = '';
      for (let i = 0; i < data.length; i += 0x8000) binary += String.fromCharCode(...data.subarray(i, i + 0x8000));
      return { width, height, base64: btoa(binary) };
    },
    { query: `${selector} [data-shading="${model}"] canvas`, event: CAPTURE_EVENT },
  );
  if ('error' in picture) throw new Error(`readViewportPixels: ${picture.error}`);
  return { width: picture.width, height: picture.height, data: fromBase64(picture.base64) };
}
