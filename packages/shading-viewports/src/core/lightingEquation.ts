import type { Rgb } from './materialPresets';
import type { PhongMaterial } from './materialPresets';

/** A 3-vector as a plain tuple. */
export type Vec3 = readonly [number, number, number];

function sub(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}
function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
function normalize(a: Vec3): Vec3 {
  const length = Math.hypot(a[0], a[1], a[2]);
  return length > 0 ? [a[0] / length, a[1] / length, a[2] / length] : [0, 0, 0];
}
function clamp01(x: number): number {
  return Math.min(1, Math.max(0, x));
}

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

// The diffuse and specular terms of one channel, written once for the colour and for the terms a tool shows.
function diffuseTerm(lambert: number, material: PhongMaterial, lightColor: Rgb, i: 0 | 1 | 2): number {
  return lightColor[i] * material.diffuse[i] * Math.max(lambert, 0);
}
function specularTerm(highlight: number, material: PhongMaterial, lightColor: Rgb, i: 0 | 1 | 2): number {
  return lightColor[i] * material.specular[i] * highlight;
}

/** ka + lc⊙kd·max(N·L, 0) + lc⊙ks·highlight, each channel clamped to [0, 1]: the sum both models share. */
function sum(lambert: number, highlight: number, material: PhongMaterial, lightColor: Rgb): Rgb {
  const channel = (i: 0 | 1 | 2) =>
    clamp01(
      material.ambient[i] +
        diffuseTerm(lambert, material, lightColor, i) +
        specularTerm(highlight, material, lightColor, i),
    );
  return [channel(0), channel(1), channel(2)];
}

/** The same sum with its terms kept: the same additions in the same order, so `color` equals `sum`'s result exactly. */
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

/** The vectors and factors of the Phong model: L, V, R, N·L, R·V and the guarded highlight. */
function phongFactors(normal: Vec3, positionEye: Vec3, lightEye: Vec3, shininess: number) {
  const L = normalize(sub(lightEye, positionEye));
  const V = normalize([-positionEye[0], -positionEye[1], -positionEye[2]]);
  const lambert = dot(normal, L);
  const R = normalize([2 * lambert * normal[0] - L[0], 2 * lambert * normal[1] - L[1], 2 * lambert * normal[2] - L[2]]);
  const RdotV = dot(R, V);
  const highlight = lambert > 0 ? Math.pow(Math.max(RdotV, 0), shininess) : 0;
  return { L, V, R, lambert, RdotV, highlight };
}

/** The vectors and factors of the Blinn-Phong model: L, V, H, N·L, N·H and the guarded highlight. */
function blinnPhongFactors(normal: Vec3, positionEye: Vec3, lightEye: Vec3, shininess: number) {
  const L = normalize(sub(lightEye, positionEye));
  const V = normalize([-positionEye[0], -positionEye[1], -positionEye[2]]);
  const lambert = dot(normal, L);
  const H = normalize([L[0] + V[0], L[1] + V[1], L[2] + V[2]]);
  const NdotH = dot(normal, H);
  const highlight = lambert > 0 ? Math.pow(Math.max(NdotH, 0), shininess) : 0;
  return { L, V, H, lambert, NdotH, highlight };
}

/**
 * The course's Phong lighting model in TypeScript, term for term the same as `shaders/lighting.glsl`:
 * colour = ka + lc⊙kd·max(N·L, 0) + (N·L > 0 ? lc⊙ks·max(R·V, 0)^shininess : 0), clamped to [0, 1],
 * with L = normalize(lightEye − positionEye), V = normalize(−positionEye), R = reflect(−L, N). All in eye space;
 * `normal` must be of unit length.
 */
export function phongLighting(
  normal: Vec3,
  positionEye: Vec3,
  lightEye: Vec3,
  material: PhongMaterial,
  lightColor: Rgb,
): Rgb {
  const f = phongFactors(normal, positionEye, lightEye, material.shininess);
  return sum(f.lambert, f.highlight, material, lightColor);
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

/**
 * The Blinn-Phong variant, term for term the same as `shaders/blinn-phong-lighting.glsl`: the Phong model with the half
 * vector H = normalize(L + V) and max(N·H, 0)^shininess in place of max(R·V, 0)^shininess, under the same N·L > 0 guard.
 */
export function blinnPhongLighting(
  normal: Vec3,
  positionEye: Vec3,
  lightEye: Vec3,
  material: PhongMaterial,
  lightColor: Rgb,
): Rgb {
  const f = blinnPhongFactors(normal, positionEye, lightEye, material.shininess);
  return sum(f.lambert, f.highlight, material, lightColor);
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
