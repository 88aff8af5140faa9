import { renderReferenceFrame } from './renderReferenceFrame';
import type { ReferenceOptions } from './referenceTypes';

/**
 * The picture one viewport of `<ShadingViewports>` should show, computed on the CPU with no WebGL: RGBA bytes,
 * `width * height * 4` of them, row 0 at the top (the layout of `ImageData` and of a PNG).
 */
export function renderReference(options: ReferenceOptions): Uint8ClampedArray {
  return renderReferenceFrame(options).pixels;
}
