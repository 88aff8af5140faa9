import type { IUniform, Vector3 } from 'three';
import { PROP_NAMES, specOf } from './propTable';
import { uniformRows, uniformTypes, type UniformRow } from './uniformRows';

/**
 * Every custom uniform of the shaders, read from the entries of the prop table that declare them (`uniforms`). A unit
 * test reads the GLSL files and fails when a declared uniform is missing here or a row is declared nowhere, so no
 * uniform can silently do nothing.
 */
export const UNIFORM_TABLE: readonly UniformRow[] = uniformRows(
  Object.fromEntries(PROP_NAMES.map((name) => [name, specOf(name)])),
);

/** The GLSL types each uniform source of a student program's `bindings` can be written as. */
export const UNIFORM_TYPES = uniformTypes(UNIFORM_TABLE);

/** Every uniform source a student program's `bindings` may name, in documentation order. */
export const UNIFORM_SOURCES: readonly string[] = Object.keys(UNIFORM_TYPES);

/** One row of the table. */
export type { UniformRow } from './uniformRows';

/** The uniforms of the table, by GLSL name, as objects shared by the materials of all viewports of one instance (made by store/shadingUniforms). */
export type ShadingUniforms = Record<string, IUniform<Vector3 | number>>;
