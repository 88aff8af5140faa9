/** The GLSL types of active attributes and uniforms the bindings deal with, by their WebGL enum. */
export const GLSL_TYPES: Readonly<Record<number, string>> = {
  0x1406: 'float',
  0x8b50: 'vec2',
  0x8b51: 'vec3',
  0x8b52: 'vec4',
  0x1404: 'int',
  0x8b53: 'ivec2',
  0x8b54: 'ivec3',
  0x8b55: 'ivec4',
  0x1405: 'uint',
  0x8dc6: 'uvec2',
  0x8dc7: 'uvec3',
  0x8dc8: 'uvec4',
  0x8b56: 'bool',
  0x8b57: 'bvec2',
  0x8b58: 'bvec3',
  0x8b59: 'bvec4',
  0x8b5a: 'mat2',
  0x8b5b: 'mat3',
  0x8b5c: 'mat4',
  0x8b5e: 'sampler2D',
  0x8b60: 'samplerCube',
  0x8b5f: 'sampler3D',
  0x8dc1: 'sampler2DArray',
  0x8b62: 'sampler2DShadow',
};

/** The GLSL type name of a WebGL type enum, e.g. `vec3`. */
export function glslTypeName(type: number): string {
  return GLSL_TYPES[type] ?? `type 0x${type.toString(16)}`;
}
