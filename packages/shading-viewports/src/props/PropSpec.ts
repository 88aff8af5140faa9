import type { ReferenceUniforms } from '../models/ReferenceShader';
import type { ShadingModel } from '../models/shadingModels';

/** A value an attribute or URL parameter is written as: text, or absent. */
export type AttributeRead = (name: string) => string | undefined;

/** How a prop is read from attributes (or URL parameters, which have the same names) and written back to them. */
export interface AttributeCodec<Input, Value> {
  /** The attribute names, kebab-case (`point-size`); several for a prop written in parts (`light`, `light-color`). */
  names: readonly string[];
  /** The prop value the attributes give, or undefined when none is set; a text that cannot be read is a sentence in `problems`. */
  read(get: AttributeRead, problems: string[]): Input | undefined;
  /** The attributes that give back `value` (a resolved value); none for the default. */
  write(value: Value): [name: string, text: string][];
}

/** The settings of a leva input, as plain data (the panel makes the leva schema from them). */
export interface PanelInputSettings {
  min?: number;
  max?: number;
  step?: number;
  /** A select of these options. */
  options?: readonly string[];
}

/**
 * One input of the panel, a lens on its prop's value: `read` gives what the input shows, `write` the prop value after
 * the user moved it (undefined to leave the value as it is). After every change of the prop, all its inputs show `read`
 * again, so inputs of one prop keep each other right (a preset picked sets the colours; a colour moved makes the
 * material "custom").
 */
export interface PanelInput<Value> {
  /** Unique in the table; leva's key (with a per-instance suffix). */
  key: string;
  label: string;
  settings?: PanelInputSettings;
  read(value: Value): number | string | boolean;
  write(value: Value, input: number | string | boolean): Value | undefined;
  /** A collapsed folder of this title, shown only when the instance has a viewport of `model`. */
  folder?: { title: string; model: ShadingModel };
}

/** The GLSL type of a uniform of the prop table. */
export type UniformType = 'float' | 'vec3';

/**
 * A uniform the prop's value reaches, declared in its entry: from it come the uniform objects every material shares,
 * their writer, the check of the GLSL declarations (tests/unit/uniformTable.test.ts), the README's table, and the name
 * student programs bind to (the uniform's name without its `u`).
 */
export interface UniformSpec<Value> {
  /** The GLSL name, `u` + camelCase, as `shaders/` declares it. */
  name: string;
  type: UniformType;
  /** What the uniform holds for a resolved value of the prop. */
  value(value: Value): number | readonly [number, number, number];
  /** The README's sentence. */
  meaning: string;
  /** The keys of the panel inputs that move it (of this entry's `panel`). */
  inputs: readonly string[];
  /** A world-space position that student programs may also bind in eye space, under this name. */
  eyeBinding?: string;
  /** A size in pixels: multiplied by the scale when a viewport is drawn at more pixels than its canvas (the export). */
  inPixels?: boolean;
}

/** One prop, defined once: what the props type, the validator, the store, the element, URL parameters and the panel read. */
export interface PropSpec<Input, Value> {
  /** The resolved value of an absent prop. */
  default: Value;
  /**
   * The value the viewports use for `input` (never undefined here). A bad input is a sentence in `problems`, saying
   * what to write instead, and gives the default, so the pictures stay up.
   */
  resolve(input: unknown, problems: string[]): Value;
  /** Whether two resolved values draw the same; default: `Object.is`. */
  equal?(a: Value, b: Value): boolean;
  /** Attribute / URL parameter form; none for props that only JavaScript can give (functions, objects of GLSL). */
  attribute?: AttributeCodec<Input, Value>;
  /** Inputs in the instance's panel. */
  panel?: readonly PanelInput<Value>[];
  /** The uniforms of the shaders its value reaches; a store prop's change rewrites them before the next frame. */
  uniforms?: readonly UniformSpec<Value>[];
  /** The prop changes the picture: it is part of every scene (props/sceneProps.ts). Set by `scenePart`. */
  scene?: SceneEffect<Value>;
  /** Type only: what a user may pass. */
  readonly input?: Input;
}

/**
 * How a prop that changes the picture reaches the reference renderer. Empty for the props the renderer reads by name
 * (light, material, rotation, zoom, scale, normalMatrix, background); a new prop that changes the shading says here
 * what it does to the reference shaders' uniforms, as its `uniforms` entry says what it does to the GLSL.
 */
export interface SceneEffect<Value> {
  /** The reference shaders' uniforms with the prop's resolved value applied. */
  reference?(value: Value, uniforms: ReferenceUniforms): ReferenceUniforms;
}

/**
 * Marks a prop as one that changes the picture: the grading config's scenes accept it, the reference renderer and the
 * grading page draw it, and the lab's scene carries it and its cache key counts it (props/sceneProps.ts).
 */
export function scenePart<Input, Value>(
  spec: PropSpec<Input, Value>,
  effect: SceneEffect<Value> = {},
): PropSpec<Input, Value> & { scene: SceneEffect<Value> } {
  return { ...spec, scene: effect };
}

/** What a user may pass for a spec. */
export type InputOf<S> = S extends PropSpec<infer Input, unknown> ? Input : never;

/** The resolved value of a spec. */
export type ValueOf<S> = S extends PropSpec<unknown, infer Value> ? Value : never;
