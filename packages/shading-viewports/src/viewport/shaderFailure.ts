import type { ShadingModel } from '../core/shadingModels';
import { ShaderCompileError } from '../programs/ShaderCompileError';
import { SHADER_SOURCES } from '../programs/shaderSources';
import { describeShaderFailure, type PreparedShader } from '../programs/studentShaders';

/**
 * The ShaderCompileError of a program that did not compile or link, from the driver's logs: what failed, the log
 * with line numbers counted in the user's own text, and the lines it points at. `prepared` is the student program
 * the viewport compiled, or undefined for our own shaders.
 */
export function shaderFailure(
  model: ShadingModel,
  prepared: PreparedShader | undefined,
  context: WebGL2RenderingContext,
  program: WebGLProgram,
  vertexShader: WebGLShader,
  fragmentShader: WebGLShader,
): ShaderCompileError {
  const original = prepared?.original ?? SHADER_SOURCES[model];
  // A complete program is compiled with three's #version and #define lines in front: the driver counts them too.
  const lineOffset = (shader: WebGLShader, own: string | undefined) => {
    const full = context.getShaderSource(shader) ?? '';
    return own !== undefined && full.endsWith(own) ? full.slice(0, full.length - own.length).split('\n').length - 1 : 0;
  };
  const failures: { stage: 'vertex' | 'fragment' | 'link'; log: string; offset: number }[] = [];
  if (!context.getShaderParameter(vertexShader, context.COMPILE_STATUS)) {
    failures.push({ stage: 'vertex', log: context.getShaderInfoLog(vertexShader) ?? '', offset: lineOffset(vertexShader, prepared?.vertexShader) });
  }
  if (!context.getShaderParameter(fragmentShader, context.COMPILE_STATUS)) {
    failures.push({ stage: 'fragment', log: context.getShaderInfoLog(fragmentShader) ?? '', offset: lineOffset(fragmentShader, prepared?.fragmentShader) });
  }
  if (failures.length === 0) failures.push({ stage: 'link', log: context.getProgramInfoLog(program) ?? '', offset: 0 });
  const complete = prepared?.complete;
  const message = failures
    .map((f) => describeShaderFailure(model, f.stage, f.log, original, complete ? { lineOffset: f.offset, version: complete.version } : undefined))
    .join('\n\n');
  const first = failures[0] as (typeof failures)[number];
  return new ShaderCompileError(model, first.stage, failures.map((f) => f.log.trim()).join('\n'), message);
}
