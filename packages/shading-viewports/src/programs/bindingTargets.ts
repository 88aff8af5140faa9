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

/** True for a binding that is a constant (a finite number, or an array of finite numbers). */
export function isBindingConstant(value: unknown): value is BindingConstant {
  if (typeof value === 'number') return Number.isFinite(value);
  return Array.isArray(value) && value.length > 0 && value.every((x) => typeof x === 'number' && Number.isFinite(x));
}
