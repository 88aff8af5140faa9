/** Names of the built-in meshes that loadMesh accepts instead of a URL. */
export const PRIMITIVE_NAMES: readonly string[] = Object.freeze([
  'sphere-low',
  'sphere',
  'cube',
  'cylinder',
  'hollow-cylinder',
  'torus',
  'teapot',
  'color-triangle',
]);

/** True when the string is one of PRIMITIVE_NAMES (exact, case-sensitive). */
export function isPrimitiveName(s: string): boolean {
  return PRIMITIVE_NAMES.includes(s);
}
