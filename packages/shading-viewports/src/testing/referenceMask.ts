import type { ReferenceFrame } from '../reference/referenceTypes';

/** Options of `referenceMask`. */
export interface ReferenceMaskOptions {
  /** Also leave out pixels next to another triangle: use it for flat shading, default: false. */
  sameTriangle?: boolean;
}

/**
 * The pixels worth comparing with a reference frame, as the package's own GPU-against-reference suite chooses them:
 * every pixel of its 3x3 neighbourhood shows the mesh (no silhouette, where coverage differs by a hair between
 * rasterisers), and with `sameTriangle` every one shows the same triangle (the GPU takes derivatives over 2x2 blocks,
 * so flat shading's pixels along an edge may use a neighbouring triangle's plane). 1 = compare, 0 = leave out.
 */
export function referenceMask(frame: Pick<ReferenceFrame, 'width' | 'height' | 'triangle'>, options: ReferenceMaskOptions = {}): Uint8Array {
  const { width, height, triangle } = frame;
  const sameTriangle = options.sameTriangle ?? false;
  const mask = new Uint8Array(width * height);
  for (let y = 1; y < height - 1; y++) {
    for (let x = 1; x < width - 1; x++) {
      const centre = triangle[y * width + x] as number;
      if (centre < 0) continue;
      let keep = true;
      for (let dy = -1; dy <= 1 && keep; dy++) {
        for (let dx = -1; dx <= 1 && keep; dx++) {
          const t = triangle[(y + dy) * width + x + dx] as number;
          if (t < 0 || (sameTriangle && t !== centre)) keep = false;
        }
      }
      mask[y * width + x] = keep ? 1 : 0;
    }
  }
  return mask;
}
