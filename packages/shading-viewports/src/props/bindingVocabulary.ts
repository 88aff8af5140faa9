/** A geometry attribute a program's own attribute can read. */
export type AttributeSource = 'position' | 'normal' | 'uv';

/**
 * A value the package provides for a program's own uniform: one of the draw's matrices or the camera position
 * (`DRAW_UNIFORM_TYPES`), or a uniform of the prop table by its name without the `u`, or its eye-space twin;
 * `UNIFORM_SOURCES` (props/uniformTable.ts) lists them all, and docs/student-shaders.md explains each.
 */
export type UniformSource = DrawUniformSource | (string & {});

/** The values of a draw itself, not of a prop: three's matrices of the object and camera, and the camera position. */
export type DrawUniformSource =
  'modelMatrix' | 'viewMatrix' | 'projectionMatrix' | 'modelViewMatrix' | 'normalMatrix' | 'cameraPosition';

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

/** The GLSL types each value of a draw can be written as (a normal matrix as a `mat4` holds the 3x3 with (0, 0, 0, 1) around it). */
export const DRAW_UNIFORM_TYPES: Readonly<Record<DrawUniformSource, readonly string[]>> = {
  modelMatrix: ['mat4'],
  viewMatrix: ['mat4'],
  projectionMatrix: ['mat4'],
  modelViewMatrix: ['mat4'],
  normalMatrix: ['mat3', 'mat4'],
  cameraPosition: ['vec3', 'vec4'],
};

/** Every attribute source, in documentation order. */
export const ATTRIBUTE_SOURCES = Object.keys(ATTRIBUTE_TYPES) as AttributeSource[];

/** True for a binding that is a constant (a finite number, or an array of finite numbers). */
export function isBindingConstant(value: unknown): value is BindingConstant {
  if (typeof value === 'number') return Number.isFinite(value);
  return Array.isArray(value) && value.length > 0 && value.every((x) => typeof x === 'number' && Number.isFinite(x));
}
