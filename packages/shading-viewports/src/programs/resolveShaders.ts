import { isShadingModel, type ShadingModel } from '../models/shadingModels';
import { MODEL_LIST, describe, isRecord } from '../props/describe';
import { ATTRIBUTE_SOURCES, UNIFORM_SOURCES, isBindingConstant, type BindingConstant, type ShaderBindings } from './bindingTargets';
import type { StudentProgram } from './studentShaders';

const PROGRAM_KEYS = ['vertexShader', 'fragmentShader', 'bindings'];
const CONSTANT_LENGTHS: Record<'attributes' | 'uniforms', readonly number[]> = { attributes: [1, 2, 3, 4], uniforms: [1, 2, 3, 4, 9, 16] };

/** One table of `bindings` (`attributes` or `uniforms`): each entry a name of what the package provides, or a constant. */
function resolveTable(
  where: string,
  kind: 'attributes' | 'uniforms',
  input: unknown,
  errors: string[],
): Record<string, string | BindingConstant> | undefined {
  if (input === undefined) return undefined;
  const sources: readonly string[] = kind === 'attributes' ? ATTRIBUTE_SOURCES : UNIFORM_SOURCES;
  const choices = `${sources.map((s) => `'${s}'`).join(', ')}, or a constant (a number or an array of ${CONSTANT_LENGTHS[kind].join(', ')} numbers)`;
  if (!isRecord(input)) {
    errors.push(`${where}.${kind} must be an object of name → ${choices}; got ${describe(input)}`);
    return undefined;
  }
  const table: Record<string, string | BindingConstant> = {};
  for (const [name, value] of Object.entries(input)) {
    if (value === undefined) continue;
    const length = typeof value === 'number' ? 1 : Array.isArray(value) ? value.length : 0;
    if (typeof value === 'string' && sources.includes(value)) table[name] = value;
    else if (isBindingConstant(value) && CONSTANT_LENGTHS[kind].includes(length)) table[name] = value;
    else errors.push(`${where}.${kind}.${name} is ${describe(value)}; use ${choices}`);
  }
  return table;
}

function resolveBindings(where: string, input: unknown, errors: string[]): ShaderBindings | undefined {
  if (input === undefined) return undefined;
  if (!isRecord(input)) {
    errors.push(`${where} must be { attributes?, uniforms? }, got ${describe(input)}`);
    return undefined;
  }
  const extra = Object.keys(input).filter((key) => key !== 'attributes' && key !== 'uniforms');
  if (extra.length > 0) errors.push(`${where}: unknown key ${extra.map(describe).join(', ')}; only attributes and uniforms are read`);
  const bindings: { attributes?: ShaderBindings['attributes']; uniforms?: ShaderBindings['uniforms'] } = {};
  const attributes = resolveTable(where, 'attributes', input.attributes, errors);
  const uniforms = resolveTable(where, 'uniforms', input.uniforms, errors);
  if (attributes) bindings.attributes = attributes as ShaderBindings['attributes'];
  if (uniforms) bindings.uniforms = uniforms as ShaderBindings['uniforms'];
  return bindings;
}

/**
 * `shaders`: per model, `{ vertexShader, fragmentShader, bindings? }`; a bad shader entry keeps our shaders, and a bad
 * binding is left out (the viewport then names the attribute or uniform that nothing feeds).
 */
export function resolveShaders(input: unknown, errors: string[]): Partial<Record<ShadingModel, StudentProgram>> {
  const shaders: Partial<Record<ShadingModel, StudentProgram>> = {};
  if (input === undefined) return shaders;
  if (!isRecord(input)) {
    errors.push(`shaders must be an object such as { phong: { vertexShader, fragmentShader } }, got ${describe(input)}`);
    return shaders;
  }
  for (const [model, pair] of Object.entries(input)) {
    if (pair === undefined) continue;
    if (!isShadingModel(model)) {
      errors.push(`shaders: unknown shading model ${describe(model)}; use ${MODEL_LIST}`);
      continue;
    }
    if (!isRecord(pair)) {
      errors.push(`shaders.${model} must be { vertexShader, fragmentShader } (two strings of GLSL), got ${describe(pair)}`);
      continue;
    }
    let ok = true;
    for (const key of ['vertexShader', 'fragmentShader'] as const) {
      const source = pair[key];
      if (typeof source !== 'string' || source.trim() === '') {
        errors.push(`shaders.${model}.${key} must be a non-empty string of GLSL, got ${describe(source)}; ${model} keeps the built-in shaders`);
        ok = false;
      }
    }
    const extra = Object.keys(pair).filter((key) => !PROGRAM_KEYS.includes(key));
    if (extra.length > 0) errors.push(`shaders.${model}: unknown key ${extra.map(describe).join(', ')}; only vertexShader, fragmentShader and bindings are read`);
    const bindings = resolveBindings(`shaders.${model}.bindings`, pair.bindings, errors);
    if (!ok) continue;
    const program: StudentProgram = { vertexShader: pair.vertexShader as string, fragmentShader: pair.fragmentShader as string };
    if (bindings) program.bindings = bindings;
    shaders[model] = program;
  }
  return shaders;
}
