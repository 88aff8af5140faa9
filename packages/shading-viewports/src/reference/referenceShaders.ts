import { phongLighting, type Vec3 } from '../core/lightingEquation';
import type { PhongMaterial, Rgb } from '../core/materialPresets';
import type { ShadingModel } from '../core/shadingModels';

/** The values every stage may read, like the uniforms of the GLSL programs. */
export interface ReferenceUniforms {
  material: PhongMaterial;
  lightColor: Rgb;
  /** The light's position in eye space (the GLSL computes it per stage with `viewMatrix`; the result is the same). */
  lightEye: Vec3;
}

/** One shading model as two functions, mirroring `shaders/<model>.vert.glsl` and `shaders/<model>.frag.glsl`. */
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

function normalize(v: Vec3): Vec3 {
  const length = Math.hypot(v[0], v[1], v[2]);
  return length > 0 ? [v[0] / length, v[1] / length, v[2] / length] : [0, 0, 0];
}

/** The three models; only *where* the lighting equation runs differs, the equation is `phongLighting` each time. */
export const REFERENCE_SHADERS: Record<ShadingModel, ReferenceShader> = {
  // flat.vert / flat.frag: only the position travels. On the GPU the fragment stage takes
  // normalize(cross(dFdx(vPositionEye), dFdy(vPositionEye))): across one triangle the eye-space position is a
  // linear function of the pixel, so both derivatives lie in the triangle's plane and their cross product is its
  // normal, on the viewer's side. That is `faceNormal`, computed once per triangle from its corners.
  flat: {
    usesNormals: false,
    vertex: (positionEye) => [positionEye[0], positionEye[1], positionEye[2]],
    fragment: (v, faceNormal, u) => phongLighting(faceNormal, [v[0] as number, v[1] as number, v[2] as number], u.lightEye, u.material, u.lightColor),
  },
  // gouraud.vert / gouraud.frag: the equation at each corner; the rasteriser blends the three colours.
  gouraud: {
    usesNormals: true,
    vertex: (positionEye, normalEye, u) => [...phongLighting(normalize(normalEye), positionEye, u.lightEye, u.material, u.lightColor)],
    fragment: (v) => [v[0] as number, v[1] as number, v[2] as number],
  },
  // phong.vert / phong.frag: position and normal are blended, and the normal made unit length again per pixel
  // (a blend of unit vectors is shorter than 1), then the equation runs for every pixel.
  phong: {
    usesNormals: true,
    vertex: (positionEye, normalEye) => [positionEye[0], positionEye[1], positionEye[2], normalEye[0], normalEye[1], normalEye[2]],
    fragment: (v, _faceNormal, u) =>
      phongLighting(normalize([v[3] as number, v[4] as number, v[5] as number]), [v[0] as number, v[1] as number, v[2] as number], u.lightEye, u.material, u.lightColor),
  },
};
