import { ATTRIBUTE_TYPES, isBindingConstant } from '../../props/bindingVocabulary';
import { UNIFORM_TYPES } from '../../props/uniformTable';
import { CONSTANT_SIZES, PROVIDED_UNIFORMS } from '../../programs/checkBindings';
import type { BindingRow } from './BindingRow';

const article = (type: string) => (/^[aeiou]/.test(type) ? `an ${type}` : `a ${type}`);
const quoted = (names: readonly string[]) => names.map((n) => `'${n}'`);
const list = (items: readonly string[], last = 'or') =>
  items.length <= 1 ? items.join('') : `${items.slice(0, -1).join(', ')} ${last} ${items[items.length - 1]}`;
const show = (source: BindingRow['source']) => (typeof source === 'string' ? `'${source}'` : JSON.stringify(source));

function sourceTable(kind: BindingRow['kind']): Readonly<Record<string, readonly string[]>> {
  return kind === 'attribute' ? ATTRIBUTE_TYPES : UNIFORM_TYPES;
}

/** What a variable of this type can be bound to: the sources written as it, and a constant where it can be one. */
function choices(kind: BindingRow['kind'], type: string): string {
  const fitting = Object.entries(sourceTable(kind))
    .filter(([, types]) => types.includes(type))
    .map(([source]) => source);
  const size = CONSTANT_SIZES[type];
  const constant =
    size === undefined || (kind === 'attribute' && !/^(float|vec[234])$/.test(type))
      ? []
      : [`a constant (${size === 1 ? 'one number' : `${size} numbers`})`];
  const all = [...quoted(fitting), ...constant];
  return all.length > 0 ? list(all) : `nothing: the package provides no ${kind} of type ${type}`;
}

/**
 * The sentence for a row of `proposeBindings` that has a problem (null for one that has none), in the program's own
 * names and what to do: "uKa is a float, but 'ambient' is written as vec3 or vec4: declare uKa as vec3, or bind it to a
 * constant (one number)".
 */
export function explainBinding(row: BindingRow): string | null {
  const { kind, name, type, source } = row;
  const t = type ?? '?';
  switch (row.problem) {
    case null:
      return null;
    case 'unbound':
      return `${kind} ${t} ${name} is not bound, and its name says nothing the package provides: bind it to ${choices(kind, t)}`;
    case 'type-guess': {
      const types = sourceTable(kind)[row.suggestion!] ?? [];
      return `${name} is ${article(t)}, but '${row.suggestion}' is written as ${list([...types])}: declare ${name} as ${types[0]} to read it, or bind it to ${choices(kind, t)}`;
    }
    case 'type': {
      const types = sourceTable(kind)[source as string] ?? [];
      return `${name} is ${article(t)}, but ${show(source)} is written as ${list([...types])}: bind ${name} to ${choices(kind, t)}, or declare it as ${types[0]}`;
    }
    case 'unknown-source':
      return `${name} is bound to ${show(source)}, which the package does not provide: ${article(t)} ${kind} can be bound to ${choices(kind, t)}`;
    case 'constant': {
      if (kind === 'attribute' && !/^(float|vec[234])$/.test(t))
        return `${name} is ${article(t)} attribute: only float attributes (float, vec2, vec3, vec4) can be held constant`;
      const size = CONSTANT_SIZES[t];
      const given = isBindingConstant(source) ? (typeof source === 'number' ? 1 : source.length) : 0;
      if (size === undefined) return `${name} is ${article(t)}, which cannot take a constant`;
      return `${name} is ${article(t)}, which takes ${size === 1 ? 'one number' : `${size} numbers`}, but is bound to a constant of ${given}`;
    }
    case 'not-in-program':
      return `${name} is bound to ${show(source)}, but the program has no active ${kind} ${name}: it is not declared, or nothing uses it and the compiler removed it (the binding is ignored)`;
    case 'three-owns':
      return `${name} is one of three's own names: three writes it into every program itself, so its binding cannot take effect; rename the uniform to bind it to something else`;
    case 'three-type':
      return `three writes ${name} into every program as ${article(PROVIDED_UNIFORMS[name]?.type ?? '?')}, but the program declares it as ${article(t)}: declare it so, or rename it and bind it`;
    case 'package-type':
      return `the package writes ${name} as ${article(PROVIDED_UNIFORMS[name]?.type ?? '?')}, but the program declares it as ${article(t)}: declare it so, or bind it`;
    case 'not-bindable':
      if (t.startsWith('sampler')) return `${name} is ${article(t)}: the package provides no textures`;
      return `${name}${row.size > 1 ? `[${row.size}]` : ''} is ${row.size > 1 || name.includes('[') ? 'a uniform array' : 'a member of a struct'}: uniform arrays and structs cannot be bound; use plain uniforms`;
  }
}
