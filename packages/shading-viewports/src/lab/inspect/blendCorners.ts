import type { CornerWeights } from './PixelInspection';

/**
 * A per-vertex value at the pixel: w₀·v₀ + w₁·v₁ + w₂·v₂, component by component, in the rasteriser's order of
 * operations. The one path for every interpolated value (the Gouraud colours, positions, normals, vertex colours).
 */
export function blendCorners(
  weights: CornerWeights,
  values: readonly [readonly number[], readonly number[], readonly number[]],
): number[] {
  const [a, b, c] = values;
  return a.map((_, i) => weights[0] * (a[i] as number) + weights[1] * (b[i] as number) + weights[2] * (c[i] as number));
}
