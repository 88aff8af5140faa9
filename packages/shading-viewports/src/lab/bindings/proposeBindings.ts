import {
  ATTRIBUTE_TYPES,
  isBindingConstant,
  type AttributeSource,
  type BindingConstant,
  type ShaderBindings,
  type UniformSource,
} from '../../props/bindingVocabulary';
import { UNIFORM_TABLE, UNIFORM_TYPES } from '../../props/uniformTable';
import { CONSTANT_SIZES, PROVIDED_UNIFORMS } from '../../programs/checkBindings';
import type { ActiveName, ActiveNames, BindingProblem, BindingRow } from './BindingRow';
import { guessSource } from './guessSource';

const FLOAT_TYPES = ['float', 'vec2', 'vec3', 'vec4'];
const has = (table: object | undefined, key: string) =>
  table !== undefined && Object.prototype.hasOwnProperty.call(table, key);

/** The GLSL types each source of a kind can be written as. */
function typesOf(kind: BindingRow['kind'], source: string): readonly string[] | undefined {
  const table: Readonly<Record<string, readonly string[]>> = kind === 'attribute' ? ATTRIBUTE_TYPES : UNIFORM_TYPES;
  return has(table, source) ? table[source] : undefined;
}

/** What is wrong with reading `binding` (a source or a constant) into a variable of this kind and type, or null. */
function bindingProblem(
  kind: BindingRow['kind'],
  type: string,
  binding: string | BindingConstant,
): BindingProblem | null {
  if (isBindingConstant(binding)) {
    const size = CONSTANT_SIZES[type];
    if (kind === 'attribute' && !FLOAT_TYPES.includes(type)) return 'constant';
    return size !== undefined && size === (typeof binding === 'number' ? 1 : binding.length) ? null : 'constant';
  }
  const types = typeof binding === 'string' ? typesOf(kind, binding) : undefined;
  if (!types) return 'unknown-source';
  return types.includes(type) ? null : 'type';
}

function row(
  kind: BindingRow['kind'],
  active: ActiveName,
  fields: Pick<BindingRow, 'source' | 'by' | 'guessed' | 'problem'> & { suggestion?: string },
): BindingRow {
  return {
    kind,
    name: active.name,
    type: active.type,
    size: active.size ?? 1,
    ...fields,
    suggestion: fields.suggestion ?? null,
  };
}

/** A row for a name with neither three's nor the package's own meaning: its current binding, a guess, or nothing. */
function boundOrGuessed(
  kind: BindingRow['kind'],
  active: ActiveName,
  current: Readonly<Record<string, unknown>> | undefined,
): BindingRow {
  if (has(current, active.name)) {
    const binding = current![active.name] as string | BindingConstant;
    return row(kind, active, {
      source: binding,
      by: 'binding',
      guessed: false,
      problem: bindingProblem(kind, active.type, binding),
    });
  }
  const guess = guessSource(kind, active.name);
  if (guess && typesOf(kind, guess)?.includes(active.type))
    return row(kind, active, { source: guess, by: 'binding', guessed: true, problem: null });
  if (guess)
    return row(kind, active, { source: null, by: null, guessed: false, problem: 'type-guess', suggestion: guess });
  return row(kind, active, { source: null, by: null, guessed: false, problem: 'unbound' });
}

function attributeRow(active: ActiveName, current: ShaderBindings['attributes']): BindingRow {
  // three hands the geometry's attributes to the program by their own names.
  const own = typesOf('attribute', active.name);
  if (own && !has(current, active.name))
    return row('attribute', active, {
      source: active.name,
      by: 'three',
      guessed: false,
      problem: own.includes(active.type) ? null : 'type',
    });
  return boundOrGuessed('attribute', active, current);
}

function uniformRow(active: ActiveName, current: ShaderBindings['uniforms']): BindingRow {
  if ((active.size ?? 1) > 1 || /[.[]/.test(active.name) || active.type.startsWith('sampler')) {
    return row('uniform', active, { source: null, by: null, guessed: false, problem: 'not-bindable' });
  }
  const provided = PROVIDED_UNIFORMS[active.name];
  if (provided?.by === 'three') {
    // three writes these into every program itself, after the material's own uniforms: a binding could not win.
    const bound = has(current, active.name) ? current![active.name] : undefined;
    const problem =
      provided.type !== active.type ? 'three-type' : bound !== undefined && bound !== active.name ? 'three-owns' : null;
    return row('uniform', active, { source: active.name, by: 'three', guessed: false, problem });
  }
  if (provided && !has(current, active.name)) {
    const source = UNIFORM_TABLE.find((entry) => entry.name === active.name)!.binding;
    return row('uniform', active, {
      source,
      by: 'package',
      guessed: false,
      problem: provided.type === active.type ? null : 'package-type',
    });
  }
  return boundOrGuessed('uniform', active, current);
}

/** The rows of bindings that name nothing the program has (kept, and flagged: another model's program may use them). */
function unusedRows(
  kind: BindingRow['kind'],
  active: readonly ActiveName[],
  current: Readonly<Record<string, unknown>> | undefined,
): BindingRow[] {
  const names = new Set(active.map((a) => a.name));
  return Object.entries(current ?? {})
    .filter(([name]) => !names.has(name))
    .map(([name, source]) => ({
      kind,
      name,
      type: null,
      size: 1,
      source: source as string | BindingConstant,
      by: 'binding',
      guessed: false,
      problem: 'not-in-program',
      suggestion: null,
    }));
}

/**
 * The bindings table the lab proposes for a program's active names: each name keeps its `current` binding (checked,
 * not replaced, when it is wrong); a name three or the package provides by itself needs none and is marked so; any
 * other is guessed where its name is obvious (case and `a`/`u`/`v_`/`u_` prefixes aside: `aVertexPosition` →
 * `position`, `uMMatrix` → `modelMatrix`, `uKa` → `ambient`, `uLightPosEye` → `lightPositionEye`) and its GLSL type is
 * one the value can be written as. Returns the bindings (every current one, plus the guesses) and one row per active
 * name, then one per current binding the program does not use. Give the active names of all the programs that share
 * one table (`mergeActiveNames`) to check them together.
 */
export function proposeBindings(
  active: ActiveNames,
  current?: ShaderBindings,
): { bindings: ShaderBindings; rows: BindingRow[] } {
  const rows = [
    ...active.attributes.filter((a) => !a.name.startsWith('gl_')).map((a) => attributeRow(a, current?.attributes)),
    ...active.uniforms.map((u) => uniformRow(u, current?.uniforms)),
    ...unusedRows('attribute', active.attributes, current?.attributes),
    ...unusedRows('uniform', active.uniforms, current?.uniforms),
  ];
  // A guess is always a source's name (a string) of its own kind.
  const guessed = <Source extends string>(kind: BindingRow['kind']) =>
    Object.fromEntries(rows.filter((r) => r.kind === kind && r.guessed).map((r) => [r.name, r.source as Source]));
  const bindings: ShaderBindings = {
    attributes: { ...current?.attributes, ...guessed<AttributeSource>('attribute') },
    uniforms: { ...current?.uniforms, ...guessed<UniformSource>('uniform') },
  };
  return { bindings, rows };
}

/** The active names of several programs that share one bindings table, each name once per kind and type. */
export function mergeActiveNames(...programs: readonly ActiveNames[]): ActiveNames {
  const merge = (lists: readonly (readonly ActiveName[])[]) => {
    const seen = new Map<string, ActiveName>();
    for (const entry of lists.flat())
      if (!seen.has(`${entry.name} ${entry.type}`)) seen.set(`${entry.name} ${entry.type}`, entry);
    return [...seen.values()];
  };
  return { attributes: merge(programs.map((p) => p.attributes)), uniforms: merge(programs.map((p) => p.uniforms)) };
}
