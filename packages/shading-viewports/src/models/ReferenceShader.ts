import type { Vec3 } from '../core/lightingEquation';
import type { PhongMaterial, Rgb } from '../core/materialPresets';

/** The values every stage of a reference shader may read, like the uniforms of the GLSL programs. */
export interface ReferenceUniforms {
  material: PhongMaterial;
  lightColor: Rgb;
  /** The light's position in eye space (the GLSL computes it per stage with `viewMatrix`; the result is the same). */
  lightEye: Vec3;
}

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
}
