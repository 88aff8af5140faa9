import type { Vec3 } from '../core/lightingEquation';
import type { LightingEquation } from '../core/lightingTerms';
import type { PhongMaterial, Rgb } from '../core/materialPresets';

/** The values every stage of a reference shader may read, like the uniforms of the GLSL programs. */
export interface ReferenceUniforms {
  material: PhongMaterial;
  lightColor: Rgb;
  /** The light's position in eye space (the GLSL computes it per stage with `viewMatrix`; the result is the same). */
  lightEye: Vec3;
}

/** The unit normal and eye-space position a shader hands the lighting equation. */
export interface LightingInputs {
  normal: Vec3;
  positionEye: Vec3;
}

/**
 * Where a shader runs the lighting equation and with which inputs, so that a tool (the lab's pixel inspector) can show
 * the equation's terms for exactly the values the shader used: per vertex from the vertex stage's inputs (Gouraud), or
 * per fragment from the interpolated varyings and the face normal (flat, Phong).
 */
export type LightingSite =
  | { stage: 'vertex'; equation: LightingEquation; inputs(positionEye: Vec3, normalEye: Vec3): LightingInputs }
  | { stage: 'fragment'; equation: LightingEquation; inputs(varyings: Float64Array, faceNormal: Vec3): LightingInputs };

/** One shading model as two functions, mirroring its vertex and fragment GLSL files, for the software reference renderer. */
export interface ReferenceShader {
  /** True when the vertex stage reads the `normal` attribute. */
  usesNormals: boolean;
  /**
   * Vertex stage: from a vertex's eye-space position and its normal through the normal matrix (not normalised,
   * exactly as `normalMatrix * normal` in GLSL), the varyings the rasteriser interpolates.
   */
  vertex(positionEye: Vec3, normalEye: Vec3, uniforms: ReferenceUniforms): number[];
  /**
   * Fragment stage: the pixel's colour from the interpolated varyings. `faceNormal` is the unit normal of the
   * triangle's plane in eye space, turned towards the viewer.
   */
  fragment(varyings: Float64Array, faceNormal: Vec3, uniforms: ReferenceUniforms): Rgb;
  /** Where it runs which lighting equation on what (the registry's models say; a variant that does not, has none). */
  lighting?: LightingSite;
}
