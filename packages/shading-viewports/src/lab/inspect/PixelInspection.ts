import type { Vec3 } from '../../core/lightingEquation';
import type { LightingTerms } from '../../core/lightingTerms';
import type { Rgb } from '../../core/materialPresets';
import type { LightingInputs } from '../../models/ReferenceShader';
import type { ShadingModel } from '../../models/shadingModels';
import type { InterpolationMode } from '../../reference/referenceTypes';

/** Three weights, one per corner of the triangle (in the order of its vertex indices), summing to 1. */
export type CornerWeights = readonly [number, number, number];

/** One corner of the inspected triangle after the vertex stage, as the reference computed it. */
export interface InspectedVertex {
  /** The vertex's number in the mesh as the component draws it (the given geometry's, unless it had to drop or split vertices). */
  index: number;
  /** Its position in the mesh's own (object) space. */
  position: Vec3;
  /** modelViewMatrix · (position, 1), in eye space. */
  positionEye: Vec3;
  /** normalMatrix · normal, not normalised, as the vertex stage gets it; null for a mesh without normals. */
  normalEye: Vec3 | null;
  /** gl_Position: projectionMatrix · positionEye, (x, y, z, w) with w = −z_eye. */
  clip: readonly [number, number, number, number];
  /**
   * Its window position: x to the right and y down in pixels (rounded to the rasteriser's sub-pixel grid, as the
   * picture was drawn), depth in [0, 1]; null when the corner is behind the near plane (the triangle was clipped).
   */
  window: { x: number; y: number; depth: number } | null;
  /** The varyings the vertex stage handed to the rasteriser (Gouraud: the colour; Phong: position and normal). */
  varyings: readonly number[];
  /** Per-vertex lighting (Gouraud): the equation at this corner, its N·L, R·V and terms; null for the other models. */
  lighting: LightingTerms | null;
}

/** The barycentric weights of the pixel centre in the triangle, each kind named after what it is. */
export interface PixelWeights {
  /**
   * α, β, γ as the course slides define them: ratios of areas in the projected (window-space) triangle,
   * α = area(P, B, C) / area(A, B, C) and so on, P the pixel centre and A, B, C the corners' window positions (the
   * rasteriser's sub-pixel positions). Linear on the screen, so not what a GPU blends varyings with. Null when the
   * triangle was clipped at the near plane: a corner behind the eye has no window position.
   */
  areaRatios: CornerWeights | null;
  /**
   * α′, β′, γ′: the perspective-correct weights the rasteriser blends varyings with, α′ = (α / w_A) / (α / w_A + β / w_B +
   * γ / w_C), w the corners' clip w. Taken from the rasteriser itself (a varying 1 at one corner and 0 at the others,
   * interpolated), so they are its very numbers, clipping included.
   */
  perspective: CornerWeights;
  /** The weights an affine rasteriser (`interpolation: 'affine'`, the classic bug) blends with, from the rasteriser likewise. */
  affine: CornerWeights;
  /** Which of `perspective` and `affine` the picture was drawn with (the options' `interpolation`). */
  used: InterpolationMode;
  /** The weights the picture was drawn with: `perspective` or `affine`, as `used` says; blend any per-vertex value with these. */
  usedWeights: CornerWeights;
}

/** What the reference computed at one pixel: its triangle, the corners, the weights, the vectors and terms, the colour. */
export interface PixelInspection {
  x: number;
  y: number;
  model: ShadingModel;
  /** The number of the triangle that won the pixel (the frame's `triangle` buffer). */
  triangle: number;
  /** The triangle's three vertex numbers, in its own order (A, B, C). */
  vertexIndices: readonly [number, number, number];
  /** The frame's RGB at the pixel, 0–255. */
  rgb: readonly [number, number, number];
  /** Window depth of the pixel, in [0, 1]. */
  depth: number;
  /** True when the near plane cut the triangle (the pixel then belongs to one piece of the cut polygon). */
  clipped: boolean;
  vertices: readonly [InspectedVertex, InspectedVertex, InspectedVertex];
  weights: PixelWeights;
  /** The varyings the fragment stage received at the pixel centre, as the rasteriser interpolated them. */
  varyings: readonly number[];
  /** The eye-space point the pixel centre shows: the corners' eye positions blended with the weights the picture uses. */
  pointEye: Vec3;
  /** The triangle's plane normal in eye space, turned to the viewer (what flat shading lights with). */
  faceNormal: Vec3;
  /** The normal and position the per-pixel lighting was given (flat: the face normal; Phong: the blended normal made unit); null for per-vertex lighting. */
  lightingInputs: LightingInputs | null;
  /** The per-pixel lighting (flat, Phong, Blinn-Phong): N, L, V, R or H, N·L, R·V or N·H, the terms; null for Gouraud or a shader that does not say how it lights. */
  lighting: LightingTerms | null;
  /** Gouraud: c = α′c₀ + β′c₁ + γ′c₂, the corners' colours blended with the weights the picture uses; null for the other models. */
  blendedVertexColor: Rgb | null;
  /** The colour the fragment stage wrote, RGB in [0, 1]: `rgb` / 255 before rounding. */
  color: Rgb;
  /** The light's position in eye space. */
  lightEye: Vec3;
}
