import type { Vec3 } from '../core/lightingEquation';

/** The unit vector along `v` (zero stays zero), as GLSL's `normalize`. */
export function normalize(v: Vec3): Vec3 {
  const length = Math.hypot(v[0], v[1], v[2]);
  return length > 0 ? [v[0] / length, v[1] / length, v[2] / length] : [0, 0, 0];
}

/** Three consecutive varyings from `offset`, as a vector. */
export function vec3At(v: Float64Array, offset: number): Vec3 {
  return [v[offset] as number, v[offset + 1] as number, v[offset + 2] as number];
}
