// Loaded on first use (component/useStudentShaders.ts): only an instance with the `shaders` prop needs it.
import { INCLUDES, type ShaderPair } from './shaderSources';
import { SHADING_MODEL_LABELS, type ShadingModel } from '../models/shadingModels';
import { ShaderCompileError } from './ShaderCompileError';
import { expandIncludes, type IncludeOptions } from './expandIncludes';
import { programForm } from './completeProgram';
import { INCLUDE_NAMES, stageName, type PreparedShader, type StudentProgram } from './studentShaders';

export { withModelPrograms } from './modelPrograms';

/** Our include files, for `expandIncludes`: each between `#line` directives numbering it as its own source string. */
function ourIncludes(stage?: 'vertex' | 'fragment'): IncludeOptions {
  return {
    read: (name) => {
      const text = INCLUDES[name];
      return text === undefined ? undefined : { id: name, text };
    },
    sourceNumber: (file) => INCLUDE_NAMES.indexOf(file.id) + 1,
    ...(stage && { stage }),
  };
}

/**
 * Replaces each `#include "file.glsl"` line by that file, between `#line` directives: the included lines count as
 * lines of their own source string (1, 2, … in `INCLUDE_NAMES` order), and the line after the include gets its own
 * number back, so a driver's "ERROR: 0:12" is line 12 of what the user wrote. Throws the problem's sentence.
 */
export function resolveIncludesKeepingLines(source: string): string {
  const expanded = expandIncludes(source, ourIncludes());
  if ('problem' in expanded) throw new Error(expanded.problem.message);
  return expanded.text;
}

/**
 * Turns the user's program into what the material compiles, or the error that an unknown include (in a shader body)
 * or two stages of different GLSL versions give.
 */
export function prepareStudentShader(
  model: ShadingModel,
  program: StudentProgram,
): PreparedShader | ShaderCompileError {
  const pair: ShaderPair = { vertexShader: program.vertexShader, fragmentShader: program.fragmentShader };
  const extra = program.bindings ? { bindings: program.bindings } : {};
  const form = programForm(pair);
  if (form.complete) {
    if ('error' in form)
      return new ShaderCompileError(
        model,
        'link',
        form.error,
        `${SHADING_MODEL_LABELS[model]} shading: ${form.error}.`,
      );
    return {
      vertexShader: form.vertexShader,
      fragmentShader: form.fragmentShader,
      original: pair,
      complete: { version: form.version },
      ...extra,
    };
  }
  const prepared: Partial<ShaderPair> = {};
  for (const stage of ['vertex', 'fragment'] as const) {
    const key = stageName(stage);
    const expanded = expandIncludes(pair[key], ourIncludes(stage));
    if ('problem' in expanded) {
      const found = expanded.problem;
      const log = `${key} line ${found.line}: ${found.message}; the includes are ${INCLUDE_NAMES.map((n) => `"${n}"`).join(', ')}`;
      return new ShaderCompileError(model, 'include', log, `${SHADING_MODEL_LABELS[model]} shading: your ${log}`, [
        found,
      ]);
    }
    // `#line 1 0`: line 1 of source string 0 is the user's first line, whatever three puts in front of it.
    prepared[key] = `#line 1 0\n${expanded.text}`;
  }
  return {
    vertexShader: prepared.vertexShader as string,
    fragmentShader: prepared.fragmentShader as string,
    original: pair,
    complete: null,
    ...extra,
  };
}
