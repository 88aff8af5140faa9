// GLSL's built-in functions in JavaScript, as the example models' references use them, and the reading of a model's
// GLSL files next to its module (by Node from the disk, by a browser from the module's server). Each function does
// what its GLSL namesake does on the GPU, including the cases a reference must get the same: normalize of a zero
// vector, clamp, smoothstep's edges, pow of 0.

/** The text of a GLSL file, `file` relative to `base` (the importing module's `import.meta.url`). */
export async function readGlsl(file, base) {
  const url = new URL(file, base);
  if (url.protocol === 'file:') {
    const { readFile } = await import('node:fs/promises');
    return readFile(url, 'utf8');
  }
  const response = await fetch(url);
  if (!response.ok) throw new Error(`The GLSL file ${url.href} answered ${response.status}; check its address.`);
  return response.text();
}

export const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
export const mul = (a, b) => [a[0] * b[0], a[1] * b[1], a[2] * b[2]];
export const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const length = (a) => Math.hypot(a[0], a[1], a[2]);

/** The unit vector along `a`; a zero vector stays zero (what the GPUs of the suite give, and the built-ins do). */
export function normalize(a) {
  const l = length(a);
  return l > 0 ? [a[0] / l, a[1] / l, a[2] / l] : [0, 0, 0];
}

/** GLSL's `reflect(I, N)`: I − 2·(N·I)·N. */
export const reflect = (i, n) => sub(i, scale(n, 2 * dot(n, i)));

export const clamp = (x, lo, hi) => Math.min(hi, Math.max(lo, x));

/** GLSL's `smoothstep(e0, e1, x)`: 0 below e0, 1 above e1, the cubic t²(3 − 2t) between. */
export function smoothstep(e0, e1, x) {
  const t = clamp((x - e0) / (e1 - e0), 0, 1);
  return t * t * (3 - 2 * t);
}

/** A colour clamped to [0, 1] per channel, as the examples' last line does. */
export const saturate = (c) => [clamp(c[0], 0, 1), clamp(c[1], 0, 1), clamp(c[2], 0, 1)];

/**
 * A world-space point in eye space. The package's camera never turns (the model does): it sits on +z at distance 3
 * looking at the origin, so three's `viewMatrix` is a translation by (0, 0, −3) and a direction is unchanged.
 */
export const eyeFromWorld = (p) => [p[0], p[1], p[2] - 3];

/** The vertex stage of every example (eye.vert.glsl): the eye-space position, then the normal, to be interpolated. */
export const eyeSpaceVertex = (positionEye, normalEye) => [...positionEye, ...normalEye];

/** The varyings of eye.vert.glsl as the fragment stage reads them: the position, and the normal made unit again. */
export function fragmentInputs(v) {
  return { P: [v[0], v[1], v[2]], N: normalize([v[3], v[4], v[5]]) };
}
