import { isShadingModel, type ShadingModel } from '../models/shadingModels';
import { ATTRIBUTE_SOURCES, isBindingConstant, type BindingConstant, type ShaderBindings } from './bindingVocabulary';
import { MODEL_LIST, describe, isRecord, sameData } from './describe';
import type { PropSpec } from './PropSpec';
import { problem, type Problem } from '../core/Problem';

/** Says a problem of a bindings value: its key path (`….uniforms.uKa`) and its sentence, which starts with that path. */
type Report = (name: string, message: string) => void;

/** A vertex and fragment shader pair, as handed to `THREE.ShaderMaterial`. */
export interface ShaderPair {
  vertexShader: string;
  fragmentShader: string;
}

/**
 * A student's program for one shading model: a vertex and a fragment shader, either complete programs as written for
 * WebGL (a `#version` line, or GLSL ES 1.00) or shader bodies for three's `ShaderMaterial` prefix, and the bindings
 * of its own attribute and uniform names to what the package provides.
 */
export interface StudentProgram extends ShaderPair {
  /** The program's own names → the package's values, e.g. `{ uniforms: { uMMatrix: 'modelMatrix' } }`, default: none. */
  bindings?: ShaderBindings;
}

/** The `shaders` prop: a viewport's own program, per shading model. */
export type StudentShaders = Partial<Record<ShadingModel, StudentProgram>>;

const PROGRAM_KEYS = ['vertexShader', 'fragmentShader', 'bindings'];
const CONSTANT_LENGTHS: Record<'attributes' | 'uniforms', readonly number[]> = {
  attributes: [1, 2, 3, 4],
  uniforms: [1, 2, 3, 4, 9, 16],
};

/** One table of `bindings` (`attributes` or `uniforms`): each entry a name of what the package provides, or a constant. */
function resolveTable(
  where: string,
  kind: 'attributes' | 'uniforms',
  input: unknown,
  report: Report,
  uniformSources: readonly string[],
): Record<string, string | BindingConstant> | undefined {
  if (input === undefined) return undefined;
  const sources: readonly string[] = kind === 'attributes' ? ATTRIBUTE_SOURCES : uniformSources;
  const choices = `${sources.map((s) => `'${s}'`).join(', ')}, or a constant (a number or an array of ${CONSTANT_LENGTHS[kind].join(', ')} numbers)`;
  if (!isRecord(input)) {
    report(`${where}.${kind}`, `${where}.${kind} must be an object of name → ${choices}; got ${describe(input)}`);
    return undefined;
  }
  const table: Record<string, string | BindingConstant> = {};
  for (const [name, value] of Object.entries(input)) {
    if (value === undefined) continue;
    const length = typeof value === 'number' ? 1 : Array.isArray(value) ? value.length : 0;
    if (typeof value === 'string' && sources.includes(value)) table[name] = value;
    else if (isBindingConstant(value) && CONSTANT_LENGTHS[kind].includes(length)) table[name] = value;
    else report(`${where}.${kind}.${name}`, `${where}.${kind}.${name} is ${describe(value)}; use ${choices}`);
  }
  return table;
}

function resolveBindings(
  where: string,
  input: unknown,
  report: Report,
  uniformSources: readonly string[],
): ShaderBindings | undefined {
  if (input === undefined) return undefined;
  if (!isRecord(input)) {
    report(where, `${where} must be { attributes?, uniforms? }, got ${describe(input)}`);
    return undefined;
  }
  const extra = Object.keys(input).filter((key) => key !== 'attributes' && key !== 'uniforms');
  if (extra.length > 0)
    report(where, `${where}: unknown key ${extra.map(describe).join(', ')}; only attributes and uniforms are read`);
  const bindings: { attributes?: ShaderBindings['attributes']; uniforms?: ShaderBindings['uniforms'] } = {};
  const attributes = resolveTable(where, 'attributes', input.attributes, report, uniformSources);
  const uniforms = resolveTable(where, 'uniforms', input.uniforms, report, uniformSources);
  if (attributes) bindings.attributes = attributes as ShaderBindings['attributes'];
  if (uniforms) bindings.uniforms = uniforms as ShaderBindings['uniforms'];
  return bindings;
}

/**
 * A `bindings` value on its own (a config's, a submission's bindings.json, the lab's), checked as the `shaders` prop
 * checks a program's: its problems as data (kind `config`, `name` the key path under `where`, e.g.
 * `bindings.uniforms.uKa`, the sentence starting with it), and the bindings with every bad entry left out.
 */
export function checkBindingsValue(
  where: string,
  input: unknown,
  uniformSources: readonly string[],
): { bindings: ShaderBindings; problems: Problem[] } {
  const problems: Problem[] = [];
  const report: Report = (name, message) => problems.push(problem('config', message, { name }));
  return { bindings: resolveBindings(where, input, report, uniformSources) ?? {}, problems };
}

/**
 * `shaders`: per model, `{ vertexShader, fragmentShader, bindings? }`; a bad shader entry keeps our shaders, and a bad
 * binding is left out (the viewport then names the attribute or uniform that nothing feeds).
 */
export function resolveShaders(input: unknown, errors: string[], uniformSources: readonly string[]): StudentShaders {
  const shaders: Partial<Record<ShadingModel, StudentProgram>> = {};
  if (input === undefined) return shaders;
  if (!isRecord(input)) {
    errors.push(
      `shaders must be an object such as { phong: { vertexShader, fragmentShader } }, got ${describe(input)}`,
    );
    return shaders;
  }
  for (const [model, pair] of Object.entries(input)) {
    if (pair === undefined) continue;
    if (!isShadingModel(model)) {
      errors.push(`shaders: unknown shading model ${describe(model)}; use ${MODEL_LIST}`);
      continue;
    }
    if (!isRecord(pair)) {
      errors.push(
        `shaders.${model} must be { vertexShader, fragmentShader } (two strings of GLSL), got ${describe(pair)}`,
      );
      continue;
    }
    let ok = true;
    for (const key of ['vertexShader', 'fragmentShader'] as const) {
      const source = pair[key];
      if (typeof source !== 'string' || source.trim() === '') {
        errors.push(
          `shaders.${model}.${key} must be a non-empty string of GLSL, got ${describe(source)}; ${model} keeps the built-in shaders`,
        );
        ok = false;
      }
    }
    const extra = Object.keys(pair).filter((key) => !PROGRAM_KEYS.includes(key));
    if (extra.length > 0)
      errors.push(
        `shaders.${model}: unknown key ${extra.map(describe).join(', ')}; only vertexShader, fragmentShader and bindings are read`,
      );
    const bindings = resolveBindings(
      `shaders.${model}.bindings`,
      pair.bindings,
      (_name, message) => errors.push(message),
      uniformSources,
    );
    if (!ok) continue;
    const program: StudentProgram = {
      vertexShader: pair.vertexShader as string,
      fragmentShader: pair.fragmentShader as string,
    };
    if (bindings) program.bindings = bindings;
    shaders[model] = program;
  }
  return shaders;
}

/**
 * The `shaders` prop's entry. The uniform sources its bindings may name come from the prop table itself (`sources`,
 * asked when a value is read), so this file needs nothing of the table.
 */
export function shadersProp(sources: () => readonly string[]): PropSpec<StudentShaders, StudentShaders> {
  return {
    default: {},
    resolve: (input, problems) => resolveShaders(input, problems, sources()),
    equal: sameData,
  };
}
