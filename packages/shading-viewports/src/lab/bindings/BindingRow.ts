import type { AttributeSource, BindingConstant, UniformSource } from '../../props/bindingVocabulary';

/** One active attribute or uniform of a linked program, by its GLSL type name. */
export interface ActiveName {
  /** The name as declared (an array without its `[0]`). */
  name: string;
  /** The GLSL type name: `vec3`, `mat4`, `sampler2D`, … */
  type: string;
  /** Array length; 1 (or absent) for a plain variable. */
  size?: number;
}

/** What a linked program reads: its active attributes and uniforms (built-ins such as `gl_VertexID` left out). */
export interface ActiveNames {
  attributes: readonly ActiveName[];
  uniforms: readonly ActiveName[];
}

/**
 * What is wrong with a row, one word each; `explainBinding` gives the sentence.
 * - `unbound`: nothing provides the name and nothing obvious matches it;
 * - `type-guess`: the name suggests a value (`suggestion`), but its GLSL type is not one that value can be written as;
 * - `type`: bound to a value that cannot be written as its GLSL type;
 * - `unknown-source`: bound to a name the package does not provide;
 * - `constant`: bound to a constant of the wrong number of components, or an attribute that cannot be held constant;
 * - `not-in-program`: bound, but the program has no such active name (the binding is ignored);
 * - `three-owns`: three writes this name into every program itself, so a binding to something else cannot win;
 * - `three-type` / `package-type`: three's or the package's own name, declared in another type than they write;
 * - `not-bindable`: a uniform array, a struct member or a sampler.
 */
export type BindingProblem =
  | 'unbound'
  | 'type-guess'
  | 'type'
  | 'unknown-source'
  | 'constant'
  | 'not-in-program'
  | 'three-owns'
  | 'three-type'
  | 'package-type'
  | 'not-bindable';

/** One attribute or uniform of the program with the value it reads: the lab's bindings table, a row each. */
export interface BindingRow {
  kind: 'attribute' | 'uniform';
  name: string;
  /** Its GLSL type; null for a binding of a name the program does not have. */
  type: string | null;
  /** Array length, 1 for a plain variable. */
  size: number;
  /** The value it reads: a geometry attribute, a value of the package, a constant, or null when nothing provides it. */
  source: AttributeSource | UniformSource | BindingConstant | null;
  /**
   * Who provides it: `binding` (the bindings table), `three` (three binds its own names itself: `position`,
   * `modelMatrix`, …), `package` (the package writes the uniforms of its prop table by their own names); null when nothing does.
   */
  by: 'binding' | 'three' | 'package' | null;
  /** True when the binding is a guess from the name (not in the current bindings). */
  guessed: boolean;
  problem: BindingProblem | null;
  /** The value the name suggests, when it could not be bound to it (`type-guess`); else null. */
  suggestion: string | null;
}
