import { glslTypeName } from './glslTypes';
export { GLSL_TYPES, glslTypeName } from './glslTypes';

import {
  ATTRIBUTE_SOURCES,
  ATTRIBUTE_TYPES,
  isBindingConstant,
  type AttributeSource,
  type BindingConstant,
  type ShaderBindings,
  type UniformSource,
} from '../props/bindingVocabulary';
import { UNIFORM_SOURCES, UNIFORM_TABLE, UNIFORM_TYPES } from '../props/uniformTable';
import { problem, type Problem } from '../core/Problem';

/**
 * Uniforms a program gets without a binding, by their own names and types: three writes its matrices and camera into
 * every program that declares them, and the package writes the uniforms of its prop table.
 */
export const PROVIDED_UNIFORMS: Readonly<Record<string, { type: string; by: 'three' | 'package' }>> = {
  modelMatrix: { type: 'mat4', by: 'three' },
  modelViewMatrix: { type: 'mat4', by: 'three' },
  projectionMatrix: { type: 'mat4', by: 'three' },
  viewMatrix: { type: 'mat4', by: 'three' },
  normalMatrix: { type: 'mat3', by: 'three' },
  cameraPosition: { type: 'vec3', by: 'three' },
  isOrthographic: { type: 'bool', by: 'three' },
  ...Object.fromEntries(UNIFORM_TABLE.map((row) => [row.name, { type: row.type, by: 'package' as const }])),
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

/** An active attribute or uniform of a linked program, as `getActiveAttrib` / `getActiveUniform` report it. */
export interface ActiveVariable {
  name: string;
  /** The WebGL type enum. */
  type: number;
  /** Array length (1 for a plain variable). */
  size: number;
}

/** What a linked program reads: its active attributes and uniforms. */
export interface ProgramInterface {
  attributes: readonly ActiveVariable[];
  uniforms: readonly ActiveVariable[];
}

/** A uniform the package writes before each draw, in the uniform's own GLSL type. */
export interface PlannedUniform {
  name: string;
  type: string;
  source: UniformSource | BindingConstant;
}

/** How to feed a program: attributes under other names, attributes held constant, and uniforms written per draw. */
export interface BindingPlan {
  /** Program attribute → the geometry attribute it reads (only where the names differ). */
  aliases: Record<string, AttributeSource>;
  /** Program attribute → the value it has at every vertex. */
  attributeConstants: Record<string, number[]>;
  /** Uniforms bound by name (those three and the package already write under their own names are not listed). */
  uniforms: PlannedUniform[];
}

const FLOAT_ATTRIBUTE_TYPES = ['float', 'vec2', 'vec3', 'vec4'];

const ATTRIBUTE_CHOICES = `${ATTRIBUTE_SOURCES.map((s) => `'${s}'`).join(', ')} or a constant`;
const UNIFORM_CHOICES = `${UNIFORM_SOURCES.map((s) => `'${s}'`).join(', ')} or a constant (a number, or an array of numbers)`;

function constantList(value: BindingConstant): number[] {
  return typeof value === 'number' ? [value] : [...value];
}

/** A binding problem about the attribute or uniform `name` (placed on its declaration later, from the sources). */
const about = (name: string, message: string): Problem => problem('binding', message, { name });

function checkConstant(name: string, what: string, type: string, value: BindingConstant, problems: Problem[]): boolean {
  const size = CONSTANT_SIZES[type];
  const given = constantList(value).length;
  if (size === undefined) {
    problems.push(about(name, `${what} cannot take a constant`));
    return false;
  }
  if (given !== size) {
    problems.push(
      about(
        name,
        `${what} is bound to a constant of ${given} number${given === 1 ? '' : 's'}; a ${type} takes ${size === 1 ? 'one number' : `${size} numbers`}`,
      ),
    );
    return false;
  }
  return true;
}

function checkAttributes(
  attributes: readonly ActiveVariable[],
  bound: ShaderBindings['attributes'],
  meshAttributes: ReadonlySet<string>,
  plan: BindingPlan,
  problems: Problem[],
) {
  for (const attribute of attributes) {
    if (attribute.name.startsWith('gl_')) continue;
    const type = glslTypeName(attribute.type);
    const what = `attribute ${type} ${attribute.name}`;
    const binding =
      bound && Object.prototype.hasOwnProperty.call(bound, attribute.name) ? bound[attribute.name] : undefined;
    if (binding !== undefined && isBindingConstant(binding)) {
      if (!FLOAT_ATTRIBUTE_TYPES.includes(type))
        problems.push(about(attribute.name, `${what} cannot be held constant (only float attributes can)`));
      else if (checkConstant(attribute.name, what, type, binding, problems))
        plan.attributeConstants[attribute.name] = constantList(binding);
      continue;
    }
    const source = (binding ?? attribute.name) as AttributeSource;
    if (!Object.prototype.hasOwnProperty.call(ATTRIBUTE_TYPES, source)) {
      problems.push(
        about(attribute.name, `${what} is not bound: add bindings.attributes.${attribute.name} = ${ATTRIBUTE_CHOICES}`),
      );
      continue;
    }
    const reads = binding === undefined ? `reads the mesh's ${source}` : `is bound to '${source}'`;
    if (!ATTRIBUTE_TYPES[source].includes(type)) {
      problems.push(
        about(
          attribute.name,
          `${what} ${reads}, which it can read as ${ATTRIBUTE_TYPES[source].join(' or ')}, not as ${type}`,
        ),
      );
    } else if (!meshAttributes.has(source)) {
      problems.push(
        about(
          attribute.name,
          `${what} ${reads}, but the mesh has no ${source === 'uv' ? 'texture coordinates (uv)' : source}`,
        ),
      );
    } else if (source !== attribute.name) {
      plan.aliases[attribute.name] = source;
    }
  }
}

/** A model's own uniform, by GLSL name: its type, and its count for an array. */
export type OwnUniformTypes = Readonly<Record<string, { type: string; count?: number }>>;

function checkUniforms(
  uniforms: readonly ActiveVariable[],
  bound: ShaderBindings['uniforms'],
  plan: BindingPlan,
  problems: Problem[],
  own: OwnUniformTypes,
) {
  for (const uniform of uniforms) {
    const type = glslTypeName(uniform.type);
    const name = uniform.name.replace(/\[0\]$/, '');
    const mine = Object.prototype.hasOwnProperty.call(own, name) ? own[name] : undefined;
    if (mine) {
      // The model writes it itself; a driver may report an array shorter than declared (its highest index used).
      if (mine.type !== type || (mine.count === undefined) !== (uniform.size === 1 && !uniform.name.endsWith(']')))
        problems.push(
          about(
            name,
            `uniform ${type} ${name}: the model declares it as ${mine.type} ${name}${mine.count ? `[${mine.count}]` : ''}`,
          ),
        );
      continue;
    }
    const what = `uniform ${type} ${name}`;
    if (uniform.size > 1 || /[.[]/.test(name)) {
      problems.push(
        about(
          name.split(/[.[]/)[0] as string, // the declared name of the array or struct
          `${what}${uniform.size > 1 ? `[${uniform.size}]` : ''}: uniform arrays and structs cannot be bound; use plain uniforms`,
        ),
      );
      continue;
    }
    if (type.startsWith('sampler')) {
      problems.push(about(name, `${what}: the package provides no textures`));
      continue;
    }
    const provided = PROVIDED_UNIFORMS[name];
    const binding = bound && Object.prototype.hasOwnProperty.call(bound, name) ? bound[name] : undefined;
    if (provided?.by === 'three') {
      // three writes these into every program itself, after the material's own uniforms: a binding could not win.
      if (provided.type !== type)
        problems.push(
          about(
            name,
            `${what}: three writes ${name} into every program as a ${provided.type}; rename your uniform and bind it`,
          ),
        );
      else if (binding !== undefined && binding !== name)
        problems.push(
          about(
            name,
            `${what}: three writes ${name} into every program itself; rename your uniform to bind it to something else`,
          ),
        );
      continue;
    }
    if (binding === undefined) {
      if (!provided)
        problems.push(about(name, `${what} is not bound: add bindings.uniforms.${name} = ${UNIFORM_CHOICES}`));
      else if (provided.type !== type)
        problems.push(
          about(name, `${what}: the package writes ${name} as a ${provided.type}; declare it so, or bind it`),
        );
      continue;
    }
    if (isBindingConstant(binding)) {
      if (checkConstant(name, what, type, binding, problems)) plan.uniforms.push({ name, type, source: binding });
      continue;
    }
    const source = binding as UniformSource;
    if (!Object.prototype.hasOwnProperty.call(UNIFORM_TYPES, source)) {
      problems.push(
        about(
          name,
          `${what} is bound to ${JSON.stringify(binding)}, which is not something the package provides: use ${UNIFORM_CHOICES}`,
        ),
      );
    } else if (!UNIFORM_TYPES[source]?.includes(type)) {
      problems.push(
        about(
          name,
          `${what} is bound to '${source}', which is written as ${UNIFORM_TYPES[source]?.join(' or ')}, not as ${type}`,
        ),
      );
    } else {
      plan.uniforms.push({ name, type, source });
    }
  }
}

/**
 * Matches a linked program's active attributes and uniforms with its bindings: every one must be provided (by three,
 * by the package under its own name, or by a binding) in a type it can be written as. Bindings of names the program
 * does not use are ignored. Returns one problem per attribute or uniform (kind `binding`, its `name`; no line yet), and the plan that feeds the program when there is none.
 */
export function checkBindings(
  program: ProgramInterface,
  bindings: ShaderBindings | undefined,
  meshAttributes: ReadonlySet<string>,
  own: OwnUniformTypes = {},
): { problems: Problem[]; plan: BindingPlan } {
  const plan: BindingPlan = { aliases: {}, attributeConstants: {}, uniforms: [] };
  const problems: Problem[] = [];
  checkAttributes(program.attributes, bindings?.attributes, meshAttributes, plan, problems);
  checkUniforms(program.uniforms, bindings?.uniforms, plan, problems, own);
  return { problems, plan };
}
