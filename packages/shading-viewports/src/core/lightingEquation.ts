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
/** `x` clamped to [0, 1]. */
export function clamp01(x: number): number {
  return Math.min(1, Math.max(0, x));
}

// The diffuse and specular terms of one channel, written once for the colour and for the terms a tool shows
// (core/lightingTerms.ts).
/** lc⊙kd·max(N·L, 0) in channel `i`. */
export function diffuseTerm(lambert: number, material: PhongMaterial, lightColor: Rgb, i: 0 | 1 | 2): number {
  return lightColor[i] * material.diffuse[i] * Math.max(lambert, 0);
}
/** lc⊙ks·highlight in channel `i`. */
export function specularTerm(highlight: number, material: PhongMaterial, lightColor: Rgb, i: 0 | 1 | 2): number {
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

/** The vectors and factors of the Phong model: L, V, R, N·L, R·V and the guarded highlight. */
export function phongFactors(normal: Vec3, positionEye: Vec3, lightEye: Vec3, shininess: number) {
  const L = normalize(sub(lightEye, positionEye));
  const V = normalize([-positionEye[0], -positionEye[1], -positionEye[2]]);
  const lambert = dot(normal, L);
  const R = normalize([2 * lambert * normal[0] - L[0], 2 * lambert * normal[1] - L[1], 2 * lambert * normal[2] - L[2]]);
  const RdotV = dot(R, V);
  const highlight = lambert > 0 ? Math.pow(Math.max(RdotV, 0), shininess) : 0;
  return { L, V, R, lambert, RdotV, highlight };
}

/** The vectors and factors of the Blinn-Phong model: L, V, H, N·L, N·H and the guarded highlight. */
export function blinnPhongFactors(normal: Vec3, positionEye: Vec3, lightEye: Vec3, shininess: number) {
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
