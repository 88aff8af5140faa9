import type { Vec3 } from '../core/lightingEquation';
import type { Rgb } from '../core/materialPresets';
import type { ReferenceUniforms } from './ReferenceShader';

/**
 * A program's own names → the package's values, as the `shaders` prop's `bindings` (props/bindingVocabulary.ts's
 * `ShaderBindings`, written here by shape: models/ is read by props/, not the other way round).
 */
export interface ModelBindings {
  attributes?: Readonly<Record<string, string | number | readonly number[]>>;
  uniforms?: Readonly<Record<string, string | number | readonly number[]>>;
}

/** The GLSL types a model's own uniform may have (each may also be a fixed-size array, `count`). */
export type OwnUniformType = 'float' | 'int' | 'bool' | 'vec2' | 'vec3' | 'vec4';

/** The value of one uniform of `type`: a number (`float`, `int`), a boolean (`bool`) or 2 to 4 numbers (`vecN`). */
export type OwnUniformScalar = number | boolean | readonly number[];

/** A uniform's value: one of its type, or `count` of them for an array. */
export type OwnUniformValue = OwnUniformScalar | readonly OwnUniformScalar[];

/**
 * One uniform of a model's own, as `defineShadingModel` takes it: its GLSL name and type, its starting value, and how
 * its control in the panel looks (a slider from `min` to `max` by `step`, a colour picker for a `color` vec3).
 */
export interface UniformDeclaration {
  /** The GLSL name, `u` + camelCase, e.g. `uBands`. */
  name: string;
  type: OwnUniformType;
  /** Its starting value: a number, a boolean, 2–4 numbers, or for an array (`count`) a list of `count` of these. */
  value: OwnUniformValue;
  /** The slider's range and step (numbers and each component of a vector), default: no range. */
  min?: number;
  max?: number;
  step?: number;
  /** The control's label in the panel, default: the name. */
  label?: string;
  /** A `vec3` that is a colour (r, g, b in 0–1): a colour picker, default: false. */
  color?: boolean;
  /** A fixed-size array of this many (`uniform vec3 uLights[2];`), default: a plain uniform. */
  count?: number;
}

/**
 * What a model's reference reads in `u`: the values of the built-in models (material, light colour, light position in
 * eye space) and the model's own uniforms by their GLSL names (`u.uBands`), as the panel and the props set them.
 */
export type ModelReferenceUniforms<Own extends object = Record<never, never>> = ReferenceUniforms &
  Own & { readonly [name: string]: unknown };

/** A model's computation in TypeScript or JavaScript, mirroring its vertex and fragment GLSL, for the reference renderer. */
export interface ModelReference<Own extends object = Record<never, never>> {
  /** From a vertex's eye-space position and its normal through the normal matrix (not normalised), the varyings. */
  vertex(positionEye: Vec3, normalEye: Vec3, u: ModelReferenceUniforms<Own>): number[];
  /** The pixel's colour (0–1) from the interpolated varyings; `faceNormal` is the triangle's unit normal, eye space. */
  fragment(varyings: Float64Array, faceNormal: Vec3, u: ModelReferenceUniforms<Own>): Rgb;
  /** Whether the vertex stage reads the mesh's normals, default: true. */
  usesNormals?: boolean;
}

/** One mistake a course catalogues for its model: a variant reference the diagnosis may name. */
export interface ModelMistake<Own extends object = Record<never, never>> {
  /** A short id, e.g. `bands-off-by-one`. */
  id: string;
  /** The sentence a student reads when the diagnosis names it. */
  description: string;
  reference: ModelReference<Own>;
}

/** What `defineShadingModel` takes. */
export interface ShadingModelDefinition<Own extends object = Record<never, never>> {
  /** The name users write (`models="flat toon"`): lower case letters, digits and `-`, not a built-in model's. */
  name: string;
  /** The human name for labels ("Toon" → "Toon shading"). */
  label: string;
  /**
   * The GLSL: complete programs (a `#version` line, or GLSL ES 1.00) or bodies for three's prefix, as the `shaders`
   * prop takes them. They read the package's values by the same names and `bindings`, and their own uniforms by theirs.
   */
  vertexShader: string;
  fragmentShader: string;
  /** The program's own names → the package's values, as in the `shaders` prop, default: none. */
  bindings?: ModelBindings;
  /** The model's own uniforms, each a control in the panel and a value of the `uniforms` prop, default: none. */
  uniforms?: readonly UniformDeclaration[];
  /** The same computation in TypeScript or JavaScript; without it the model draws but is neither compared nor graded. */
  reference?: ModelReference<Own>;
  /** Variant references of known mistakes, for the diagnosis, default: none. */
  mistakes?: readonly ModelMistake<Own>[];
}

/** A model made by `defineShadingModel`: frozen, usable wherever a built-in model's name is. */
export interface CustomShadingModel<Own extends object = Record<never, never>> extends Readonly<
  Omit<ShadingModelDefinition<Own>, 'uniforms' | 'mistakes'>
> {
  /** Marks the object as a model (`models={['flat', toon]}` tells it from a name by this). */
  readonly kind: 'shading-model';
  readonly uniforms: readonly Readonly<UniformDeclaration>[];
  readonly mistakes: readonly ModelMistake<Own>[];
}

/** A custom model of any own uniforms. */
export type AnyCustomShadingModel = CustomShadingModel<object>;

/** The sentence the lab and the grader show for a model without a reference. */
export function noReferenceSentence(label: string): string {
  return `${label} shading has no reference, so its pictures are drawn but not compared or graded.`;
}
