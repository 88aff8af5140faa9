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

/** ka + lc⊙kd·max(N·L, 0) + lc⊙ks·highlight, each channel clamped to [0, 1]: the sum both models share. */
function sum(lambert: number, highlight: number, material: PhongMaterial, lightColor: Rgb): Rgb {
  const channel = (i: 0 | 1 | 2) =>
    clamp01(material.ambient[i] + lightColor[i] * material.diffuse[i] * Math.max(lambert, 0) + lightColor[i] * material.specular[i] * highlight);
  return [channel(0), channel(1), channel(2)];
}

/**
 * The course's Phong lighting model in TypeScript, term for term the same as `shaders/lighting.glsl`:
 * colour = ka + lc⊙kd·max(N·L, 0) + (N·L > 0 ? lc⊙ks·max(R·V, 0)^shininess : 0), clamped to [0, 1],
 * with L = normalize(lightEye − positionEye), V = normalize(−positionEye), R = reflect(−L, N). All in eye space;
 * `normal` must be of unit length.
 */
export function phongLighting(normal: Vec3, positionEye: Vec3, lightEye: Vec3, material: PhongMaterial, lightColor: Rgb): Rgb {
  const L = normalize(sub(lightEye, positionEye));
  const V = normalize([-positionEye[0], -positionEye[1], -positionEye[2]]);
  const lambert = dot(normal, L);
  const R = normalize([2 * lambert * normal[0] - L[0], 2 * lambert * normal[1] - L[1], 2 * lambert * normal[2] - L[2]]);
  const highlight = lambert > 0 ? Math.pow(Math.max(dot(R, V), 0), material.shininess) : 0;
  return sum(lambert, highlight, material, lightColor);
}

/**
 * The Blinn-Phong variant, term for term the same as `shaders/blinn-phong-lighting.glsl`: the Phong model with the half
 * vector H = normalize(L + V) and max(N·H, 0)^shininess in place of max(R·V, 0)^shininess, under the same N·L > 0 guard.
 */
export function blinnPhongLighting(normal: Vec3, positionEye: Vec3, lightEye: Vec3, material: PhongMaterial, lightColor: Rgb): Rgb {
  const L = normalize(sub(lightEye, positionEye));
  const V = normalize([-positionEye[0], -positionEye[1], -positionEye[2]]);
  const lambert = dot(normal, L);
  const H = normalize([L[0] + V[0], L[1] + V[1], L[2] + V[2]]);
  const highlight = lambert > 0 ? Math.pow(Math.max(dot(normal, H), 0), material.shininess) : 0;
  return sum(lambert, highlight, material, lightColor);
}
