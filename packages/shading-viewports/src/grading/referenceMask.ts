import type { ReferenceFrame } from '../reference/referenceTypes';

/** Options of `referenceMask`. */
export interface ReferenceMaskOptions {
  /** Also leave out pixels next to another triangle: use it for flat shading, default: false. */
  sameTriangle?: boolean;
}

/** True when triangles `a` and `b` share a corner position. */
function touching(corners: Uint32Array, a: number, b: number): boolean {
  for (let i = 0; i < 3; i++) {
    const corner = corners[3 * a + i];
    if (corner === corners[3 * b] || corner === corners[3 * b + 1] || corner === corners[3 * b + 2]) return true;
  }
  return false;
}

/**
 * The pixels worth comparing with a reference frame, as the package's own GPU-against-reference suite chooses them:
 * every pixel of its 3x3 neighbourhood shows the mesh (no silhouette, where coverage differs by a hair between
 * rasterisers), and shows the centre's triangle or one touching it (no occlusion edge either: where one part of the
 * mesh passes in front of another, such as a lid over its rim, the same hair decides which part a pixel shows); with
 * `sameTriangle` every one shows the very same triangle (the GPU and the reference may give a pixel on an edge to
 * different triangles, and a flat-shaded face has its own colour). A frame without `corners` is judged by silhouettes
 * only. 1 = compare, 0 = leave out.
 */
export function referenceMask(
  frame: Pick<ReferenceFrame, 'width' | 'height' | 'triangle'> & { corners?: Uint32Array },
  options: ReferenceMaskOptions = {},
): Uint8Array {
  const { width, height, triangle, corners } = frame;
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
          if (t < 0 || (t !== centre && (sameTriangle || (corners !== undefined && !touching(corners, centre, t)))))
            keep = false;
        }
      }
      mask[y * width + x] = keep ? 1 : 0;
    }
  }
  return mask;
}
