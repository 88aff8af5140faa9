// Loaded on first use (component/useStudentShaders.ts): only an instance with the `shaders` prop needs it.
import { INCLUDES, type ShaderPair } from './shaderSources';
import { SHADING_MODEL_LABELS, type ShadingModel } from '../models/shadingModels';
import { ShaderCompileError } from './ShaderCompileError';
import { problem } from '../core/Problem';
import { programForm } from './completeProgram';
import { INCLUDE_NAMES, stageName, type PreparedShader, type StudentProgram } from './studentShaders';

const INCLUDE_LINE = /^[ \t]*#include[ \t]+"([^"]*)"[ \t]*$/;
const MAX_INCLUDE_DEPTH = 16;

class MissingInclude extends Error {
  constructor(
    readonly include: string,
    readonly line: number,
  ) {
    super(`unknown include "${include}"`);
  }
}

/**
 * Replaces each `#include "file.glsl"` line by that file, between `#line` directives: the included lines count as
 * lines of their own source string (1, 2, … in `INCLUDE_NAMES` order), and the line after the include gets its own
 * number back, so a driver's "ERROR: 0:12" is line 12 of what the user wrote.
 */
export function resolveIncludesKeepingLines(source: string, file = 0, depth = 0): string {
  if (depth > MAX_INCLUDE_DEPTH) throw new Error(`includes nested more than ${MAX_INCLUDE_DEPTH} deep`);
  const lines = source.split('\n');
  const out: string[] = [];
  lines.forEach((line, index) => {
    const match = INCLUDE_LINE.exec(line);
    if (!match) {
      out.push(line);
      return;
    }
    const name = match[1] as string;
    const included = INCLUDES[name];
    if (included === undefined) throw new MissingInclude(name, index + 1);
    const number = INCLUDE_NAMES.indexOf(name) + 1;
    out.push(
      `#line 1 ${number}`,
      resolveIncludesKeepingLines(included, number, depth + 1),
      `#line ${index + 2} ${file}`,
    );
  });
  return out.join('\n');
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
    try {
      // `#line 1 0`: line 1 of source string 0 is the user's first line, whatever three puts in front of it.
      prepared[key] = `#line 1 0\n${resolveIncludesKeepingLines(pair[key])}`;
    } catch (error) {
      const what =
        error instanceof MissingInclude ? `line ${error.line}: ${error.message}` : String((error as Error).message);
      const log = `${key} ${what}; the includes are ${INCLUDE_NAMES.map((n) => `"${n}"`).join(', ')}`;
      const problems = [
        problem('include', error instanceof MissingInclude ? error.message : what, {
          stage,
          line: error instanceof MissingInclude ? error.line : null,
          name: error instanceof MissingInclude ? error.include : null,
        }),
      ];
      return new ShaderCompileError(
        model,
        'include',
        log,
        `${SHADING_MODEL_LABELS[model]} shading: your ${log}`,
        problems,
      );
    }
  }
  return {
    vertexShader: prepared.vertexShader as string,
    fragmentShader: prepared.fragmentShader as string,
    original: pair,
    complete: null,
    ...extra,
  };
}
