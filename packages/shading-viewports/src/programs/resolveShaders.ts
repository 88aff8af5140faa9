import { isShadingModel, type ShadingModel } from '../core/shadingModels';
import { MODEL_LIST, describe, isRecord } from '../props/describe';
import type { ShaderPair } from './shaderSources';

/** `shaders`: per model, `{ vertexShader, fragmentShader }` strings of GLSL; a bad entry keeps our shaders. */
export function resolveShaders(input: unknown, errors: string[]): Partial<Record<ShadingModel, ShaderPair>> {
  const shaders: Partial<Record<ShadingModel, ShaderPair>> = {};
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
    const extra = Object.keys(pair).filter((key) => key !== 'vertexShader' && key !== 'fragmentShader');
    if (extra.length > 0) errors.push(`shaders.${model}: unknown key ${extra.map(describe).join(', ')}; only vertexShader and fragmentShader are read`);
    if (ok) shaders[model] = { vertexShader: pair.vertexShader as string, fragmentShader: pair.fragmentShader as string };
  }
  return shaders;
}

