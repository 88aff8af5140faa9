import type { ClipVertex } from './clipTriangle';
import type { InterpolationMode } from './referenceTypes';

/** Called once per pixel a triangle covers: the pixel, its window depth and the interpolated varyings. */
export type FragmentCallback = (x: number, y: number, depth: number, varyings: Float64Array) => void;

/** A rectangle of whole pixels: its top-left pixel and its size. */
export interface PixelRectangle {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** A corner in window coordinates: x to the right and y downwards in pixels, depth in [0, 1], and 1 / w. */
export interface WindowVertex {
  x: number;
  y: number;
  depth: number;
  inverseW: number;
  varyings: readonly number[];
}

/**
 * The perspective divide and the viewport transform: clip space to pixels (row 0 at the top, like an image). With
 * `subpixelBits` the position is rounded to 1 / 2^bits of a pixel, as a GPU's rasteriser holds it in fixed point
 * (which decides, for a sliver thinner than a pixel, which pixel centres it covers).
 */
export function toWindow(v: ClipVertex, width: number, height: number, subpixelBits: number): WindowVertex {
  const [x, y, z, w] = v.position;
  const inverseW = 1 / w;
  const steps = 2 ** subpixelBits;
  const snap = subpixelBits > 0 ? (p: number) => Math.round(p * steps) / steps : (p: number) => p;
  // Normalised device coordinates are in [−1, 1] with +y up; pixels count from the top-left corner.
  return {
    x: snap((x * inverseW + 1) * 0.5 * width),
    y: snap((1 - y * inverseW) * 0.5 * height),
    depth: (z * inverseW + 1) * 0.5,
    inverseW,
    varyings: v.varyings,
  };
}

/**
 * The edge function: twice the signed area of the triangle (a, b, p), positive on one side of the line a→b and
 * negative on the other. It is computed with the two ends in a fixed order (and negated if they were swapped), so
 * two triangles sharing an edge get exactly opposite values at every pixel: no pixel is drawn twice and none is
 * missed along the edge, even in floating point (GPUs get the same guarantee from fixed-point coordinates).
 */
function edgeFunction(a: WindowVertex, b: WindowVertex, px: number, py: number): number {
  const swap = a.x > b.x || (a.x === b.x && a.y > b.y);
  const [p, q] = swap ? [b, a] : [a, b];
  const value = (q.x - p.x) * (py - p.y) - (q.y - p.y) * (px - p.x);
  return swap ? -value : value;
}

/**
 * The top-left fill rule, for a pixel centre exactly on an edge: it belongs to the triangle only if the edge is a
 * left edge (the inside is to its right) or a top edge (horizontal, the inside below it). `orientation` is the sign
 * of the triangle's area, which says on which side of a→b the inside lies.
 */
function ownsEdge(a: WindowVertex, b: WindowVertex, orientation: number): boolean {
  // The direction in which orientation · edgeFunction grows, i.e. the edge's normal pointing into the triangle.
  const inwardX = -(b.y - a.y) * orientation;
  const inwardY = (b.x - a.x) * orientation;
  return inwardX > 0 || (inwardX === 0 && inwardY > 0);
}

/**
 * Draws one triangle: finds every pixel whose centre (x + 0.5, y + 0.5) lies inside it and hands each to `emit`
 * with its depth and varyings. Barycentric weights come from the edge functions; depth is interpolated linearly
 * on the screen (z / w is), and the varyings perspective-correctly: v / w and 1 / w are linear on the screen, so
 * v = Σλᵢ·vᵢ/wᵢ ÷ Σλᵢ/wᵢ. With `interpolation: 'affine'` they are blended with the screen weights λᵢ directly,
 * which is wrong for any triangle not parallel to the screen (textures on early consoles wobbled for this reason).
 * `subpixelBits` (default 0: exact) rounds the corners' window positions to that fixed-point precision first.
 * `scissor` (default: the whole image) limits the pixels visited to a rectangle, as WebGL's scissor test does.
 */
export function rasterizeTriangle(
  clipA: ClipVertex,
  clipB: ClipVertex,
  clipC: ClipVertex,
  width: number,
  height: number,
  interpolation: InterpolationMode,
  emit: FragmentCallback,
  subpixelBits = 0,
  scissor?: PixelRectangle,
): void {
  const a = toWindow(clipA, width, height, subpixelBits);
  const b = toWindow(clipB, width, height, subpixelBits);
  const c = toWindow(clipC, width, height, subpixelBits);
  const area = edgeFunction(a, b, c.x, c.y);
  // A triangle seen edge-on covers no pixel. Both windings are drawn: there is no back-face culling.
  if (area === 0 || !Number.isFinite(area)) return;
  const orientation = Math.sign(area);
  const ownsBC = ownsEdge(b, c, orientation);
  const ownsCA = ownsEdge(c, a, orientation);
  const ownsAB = ownsEdge(a, b, orientation);

  // Only the pixels whose centres can be inside: the bounding box, cut to the image (and the scissor rectangle).
  const left = scissor ? scissor.x : 0;
  const top = scissor ? scissor.y : 0;
  const right = scissor ? scissor.x + scissor.width - 1 : width - 1;
  const bottom = scissor ? scissor.y + scissor.height - 1 : height - 1;
  const minX = Math.max(0, left, Math.ceil(Math.min(a.x, b.x, c.x) - 0.5));
  const maxX = Math.min(width - 1, right, Math.floor(Math.max(a.x, b.x, c.x) - 0.5));
  const minY = Math.max(0, top, Math.ceil(Math.min(a.y, b.y, c.y) - 0.5));
  const maxY = Math.min(height - 1, bottom, Math.floor(Math.max(a.y, b.y, c.y) - 0.5));

  const count = a.varyings.length;
  const varyings = new Float64Array(count);
  for (let y = minY; y <= maxY; y++) {
    const py = y + 0.5;
    for (let x = minX; x <= maxX; x++) {
      const px = x + 0.5;
      // Each edge function, made positive inside, is the weight of the opposite corner times the area.
      const wA = edgeFunction(b, c, px, py) * orientation;
      const wB = edgeFunction(c, a, px, py) * orientation;
      const wC = edgeFunction(a, b, px, py) * orientation;
      if (wA < 0 || wB < 0 || wC < 0) continue;
      if ((wA === 0 && !ownsBC) || (wB === 0 && !ownsCA) || (wC === 0 && !ownsAB)) continue;

      // Screen-space barycentric weights, summing to 1.
      const total = wA + wB + wC;
      const lA = wA / total;
      const lB = wB / total;
      const lC = wC / total;
      const depth = lA * a.depth + lB * b.depth + lC * c.depth;

      let kA = lA;
      let kB = lB;
      let kC = lC;
      if (interpolation === 'perspective') {
        const qA = lA * a.inverseW;
        const qB = lB * b.inverseW;
        const qC = lC * c.inverseW;
        const q = qA + qB + qC;
        kA = qA / q;
        kB = qB / q;
        kC = qC / q;
      }
      for (let i = 0; i < count; i++) {
        varyings[i] = kA * (a.varyings[i] as number) + kB * (b.varyings[i] as number) + kC * (c.varyings[i] as number);
      }
      emit(x, y, depth, varyings);
    }
  }
}
