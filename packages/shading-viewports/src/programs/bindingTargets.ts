/** A geometry attribute a program's own attribute can read. */
export type AttributeSource = 'position' | 'normal' | 'uv';

/** A value the package provides for a program's own uniform. */
export type UniformSource =
  | 'modelMatrix'
  | 'viewMatrix'
  | 'projectionMatrix'
  | 'modelViewMatrix'
  | 'normalMatrix'
  | 'lightPosition'
  | 'lightPositionEye'
  | 'lightColor'
  | 'ambient'
  | 'diffuse'
  | 'specular'
  | 'shininess'
  | 'cameraPosition'
  | 'pointSize';

/** A fixed value: a number, or the components of a vector (a matrix column by column). */
export type BindingConstant = number | readonly number[];

/**
 * The `bindings` of a student program: which of the package's values each of the program's own names reads,
 * e.g. `{ attributes: { aPosition: 'position' }, uniforms: { uMMatrix: 'modelMatrix', lightIntensity: 1 } }`.
 */
export interface ShaderBindings {
  /** Attribute name → a geometry attribute, or a constant the attribute holds at every vertex. */
  attributes?: Readonly<Record<string, AttributeSource | BindingConstant>>;
  /** Uniform name → a value of the package, or a constant. */
  uniforms?: Readonly<Record<string, UniformSource | BindingConstant>>;
}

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

/** The GLSL types an attribute may have to read each geometry attribute (missing components are filled as WebGL does: 0, 0, 0, 1). */
export const ATTRIBUTE_TYPES: Readonly<Record<AttributeSource, readonly string[]>> = {
  position: ['vec3', 'vec4'],
  normal: ['vec3', 'vec4'],
  uv: ['vec2', 'vec3', 'vec4'],
};

/** The GLSL types each source can be written as; a position as a `vec4` gets w = 1, a colour a = 1. */
export const UNIFORM_TYPES: Readonly<Record<UniformSource, readonly string[]>> = {
  modelMatrix: ['mat4'],
  viewMatrix: ['mat4'],
  projectionMatrix: ['mat4'],
  modelViewMatrix: ['mat4'],
  normalMatrix: ['mat3', 'mat4'],
  lightPosition: ['vec3', 'vec4'],
  lightPositionEye: ['vec3', 'vec4'],
  lightColor: ['vec3', 'vec4'],
  ambient: ['vec3', 'vec4'],
  diffuse: ['vec3', 'vec4'],
  specular: ['vec3', 'vec4'],
  shininess: ['float'],
  cameraPosition: ['vec3', 'vec4'],
  pointSize: ['float'],
};

/** Every attribute source, in documentation order. */
export const ATTRIBUTE_SOURCES = Object.keys(ATTRIBUTE_TYPES) as AttributeSource[];

/** Every uniform source, in documentation order. */
export const UNIFORM_SOURCES = Object.keys(UNIFORM_TYPES) as UniformSource[];

/**
 * Uniforms a program gets without a binding, by their own names and types: three writes its matrices and camera into
 * every program that declares them, and the package writes its table of uniforms (`uLightPosition`, …).
 */
export const PROVIDED_UNIFORMS: Readonly<Record<string, { type: string; by: 'three' | 'package' }>> = {
  modelMatrix: { type: 'mat4', by: 'three' },
  modelViewMatrix: { type: 'mat4', by: 'three' },
  projectionMatrix: { type: 'mat4', by: 'three' },
  viewMatrix: { type: 'mat4', by: 'three' },
  normalMatrix: { type: 'mat3', by: 'three' },
  cameraPosition: { type: 'vec3', by: 'three' },
  isOrthographic: { type: 'bool', by: 'three' },
  uLightPosition: { type: 'vec3', by: 'package' },
  uLightColor: { type: 'vec3', by: 'package' },
  uAmbient: { type: 'vec3', by: 'package' },
  uDiffuse: { type: 'vec3', by: 'package' },
  uSpecular: { type: 'vec3', by: 'package' },
  uShininess: { type: 'float', by: 'package' },
  uPointSize: { type: 'float', by: 'package' },
};

/** The number of components a constant needs to fill a uniform or attribute of this GLSL type (matrices column by column). */
export const CONSTANT_SIZES: Readonly<Record<string, number>> = {
  float: 1,
  int: 1,
  uint: 1,
  bool: 1,
  vec2: 2,
  ivec2: 2,
  uvec2: 2,
  bvec2: 2,
  vec3: 3,
  ivec3: 3,
  uvec3: 3,
  bvec3: 3,
  vec4: 4,
  ivec4: 4,
  uvec4: 4,
  bvec4: 4,
  mat2: 4,
  mat3: 9,
  mat4: 16,
};

/** True for a binding that is a constant (a finite number, or an array of finite numbers). */
export function isBindingConstant(value: unknown): value is BindingConstant {
  if (typeof value === 'number') return Number.isFinite(value);
  return Array.isArray(value) && value.length > 0 && value.every((x) => typeof x === 'number' && Number.isFinite(x));
}
