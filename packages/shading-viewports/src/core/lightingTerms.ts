// The lighting equations of core/lightingEquation.ts with every value kept on the way to the colour, for tools that
// show the steps (the lab's pixel inspector). A module of its own, so that the main entry, which draws with the plain
// equations only, does not carry them.
import type { PhongMaterial, Rgb } from './materialPresets';
import { blinnPhongFactors, clamp01, diffuseTerm, phongFactors, specularTerm, type Vec3 } from './lightingEquation';

/**
 * Every value the lighting equation computes on its way to a colour, for tools that show the steps (the lab's pixel
 * inspector); all in eye space, colours RGB in [0, 1] before the clamp except `color`.
 */
export interface LightingTerms {
  /** The unit normal the equation was given. */
  N: Vec3;
  /** The unit vector to the light, normalize(lightEye − positionEye). */
  L: Vec3;
  /** The unit vector to the eye, normalize(−positionEye). */
  V: Vec3;
  /** Phong: the reflected light direction, normalize(reflect(−L, N)); null for Blinn-Phong. */
  R: Vec3 | null;
  /** Blinn-Phong: the half vector, normalize(L + V); null for Phong. */
  H: Vec3 | null;
  /** N·L, not clamped (the diffuse term uses max(N·L, 0), the specular term needs N·L > 0). */
  NdotL: number;
  /** Phong: R·V, not clamped; null for Blinn-Phong. */
  RdotV: number | null;
  /** Blinn-Phong: N·H, not clamped; null for Phong. */
  NdotH: number | null;
  /** The highlight factor: N·L > 0 ? max(R·V or N·H, 0)^shininess : 0. */
  highlight: number;
  /** ka. */
  ambient: Rgb;
  /** lc⊙kd·max(N·L, 0). */
  diffuse: Rgb;
  /** lc⊙ks·highlight. */
  specular: Rgb;
  /** ambient + diffuse + specular, before the clamp (a channel over 1 is a washed-out highlight). */
  sum: Rgb;
  /** The sum with each channel clamped to [0, 1]: the colour the shader writes. */
  color: Rgb;
}

/**
 * lightingEquation.ts's sum with its terms kept: the same additions in the same order, so `color` equals its result
 * exactly.
 */
function sumTerms(
  lambert: number,
  highlight: number,
  material: PhongMaterial,
  lightColor: Rgb,
): Pick<LightingTerms, 'ambient' | 'diffuse' | 'specular' | 'sum' | 'color'> {
  const diffuse: Rgb = [
    diffuseTerm(lambert, material, lightColor, 0),
    diffuseTerm(lambert, material, lightColor, 1),
    diffuseTerm(lambert, material, lightColor, 2),
  ];
  const specular: Rgb = [
    specularTerm(highlight, material, lightColor, 0),
    specularTerm(highlight, material, lightColor, 1),
    specularTerm(highlight, material, lightColor, 2),
  ];
  const total = (i: 0 | 1 | 2) => material.ambient[i] + diffuse[i] + specular[i];
  const unclamped: Rgb = [total(0), total(1), total(2)];
  return {
    ambient: material.ambient,
    diffuse,
    specular,
    sum: unclamped,
    color: [clamp01(unclamped[0]), clamp01(unclamped[1]), clamp01(unclamped[2])],
  };
}

/** `phongLighting` with every value on its way to the colour (its `color` is `phongLighting`'s result, exactly). */
export function phongLightingTerms(
  normal: Vec3,
  positionEye: Vec3,
  lightEye: Vec3,
  material: PhongMaterial,
  lightColor: Rgb,
): LightingTerms {
  const f = phongFactors(normal, positionEye, lightEye, material.shininess);
  return {
    N: normal,
    L: f.L,
    V: f.V,
    R: f.R,
    H: null,
    NdotL: f.lambert,
    RdotV: f.RdotV,
    NdotH: null,
    highlight: f.highlight,
    ...sumTerms(f.lambert, f.highlight, material, lightColor),
  };
}

/** `blinnPhongLighting` with every value on its way to the colour (its `color` is `blinnPhongLighting`'s result, exactly). */
export function blinnPhongLightingTerms(
  normal: Vec3,
  positionEye: Vec3,
  lightEye: Vec3,
  material: PhongMaterial,
  lightColor: Rgb,
): LightingTerms {
  const f = blinnPhongFactors(normal, positionEye, lightEye, material.shininess);
  return {
    N: normal,
    L: f.L,
    V: f.V,
    R: null,
    H: f.H,
    NdotL: f.lambert,
    RdotV: null,
    NdotH: f.NdotH,
    highlight: f.highlight,
    ...sumTerms(f.lambert, f.highlight, material, lightColor),
  };
}

/** The lighting equations by name, for a shader that says which one it runs (`ReferenceShader.lighting`). */
export const LIGHTING_EQUATIONS = { phong: phongLightingTerms, 'blinn-phong': blinnPhongLightingTerms } as const;

/** The name of a lighting equation: `'phong'` (R·V) or `'blinn-phong'` (N·H). */
export type LightingEquation = keyof typeof LIGHTING_EQUATIONS;
