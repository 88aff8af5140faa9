import type { WebGLRenderer } from 'three';
import type { ShadingModel } from '../models/shadingModels';
import { ShaderCompileError } from '../programs/ShaderCompileError';
import { SHADER_SOURCES } from '../programs/shaderSources';
import { linkProblems, placeSyntaxErrors, withoutRepeats } from '../programs/placeCompileProblems';
import { describeShaderFailure, logProblems, type PreparedShader } from '../programs/studentShaders';

/** What the driver said of a program that did not compile or link, read when three reported it. */
export interface ShaderLogs {
  vertex: { compiled: boolean; log: string; source: string };
  fragment: { compiled: boolean; log: string; source: string };
  program: string;
}

// Programs are shared by every viewport on the page that compiles the same text, and three checks each once: what it
// found is kept here for all of them (the shader objects are deleted right after the check).
const failed = new WeakMap<WebGLProgram, ShaderLogs>();

/** For `renderer.debug.onShaderError`: keeps the logs of a program that did not compile or link. */
export function recordShaderFailure(
  context: WebGLRenderingContext,
  program: WebGLProgram,
  vertexShader: WebGLShader,
  fragmentShader: WebGLShader,
): void {
  const stage = (shader: WebGLShader) => ({
    compiled: !!context.getShaderParameter(shader, context.COMPILE_STATUS),
    log: context.getShaderInfoLog(shader) ?? '',
    source: context.getShaderSource(shader) ?? '',
  });
  failed.set(program, {
    vertex: stage(vertexShader),
    fragment: stage(fragmentShader),
    program: context.getProgramInfoLog(program) ?? '',
  });
}

/** The part of three's per-material record that says which program a material was compiled to. */
interface MaterialProperties {
  currentProgram?: { program: WebGLProgram };
}

/** The logs of the program `material` was compiled to, when it failed; undefined when it works or is not compiled yet. */
export function failedProgramOf(renderer: WebGLRenderer, material: object): ShaderLogs | undefined {
  const program = (renderer.properties.get(material) as MaterialProperties).currentProgram?.program;
  return program ? failed.get(program) : undefined;
}

/**
 * The ShaderCompileError of a program that did not compile or link, from the driver's logs: what failed, the log
 * with line numbers counted in the user's own text, and the lines it points at. `prepared` is the student program
 * the viewport compiled, or undefined for our own shaders.
 */
export function shaderFailure(
  model: ShadingModel,
  prepared: PreparedShader | undefined,
  logs: ShaderLogs,
): ShaderCompileError {
  const original = prepared?.original ?? SHADER_SOURCES[model] ?? { vertexShader: '', fragmentShader: '' };
  // A complete program is compiled with three's #version and #define lines in front: the driver counts them too.
  const lineOffset = (full: string, own: string | undefined) =>
    own !== undefined && full.endsWith(own) ? full.slice(0, full.length - own.length).split('\n').length - 1 : 0;
  const failures: { stage: 'vertex' | 'fragment' | 'link'; log: string; offset: number }[] = [];
  if (!logs.vertex.compiled)
    failures.push({
      stage: 'vertex',
      log: logs.vertex.log,
      offset: lineOffset(logs.vertex.source, prepared?.vertexShader),
    });
  if (!logs.fragment.compiled)
    failures.push({
      stage: 'fragment',
      log: logs.fragment.log,
      offset: lineOffset(logs.fragment.source, prepared?.fragmentShader),
    });
  if (failures.length === 0) failures.push({ stage: 'link', log: logs.program, offset: 0 });
  const complete = prepared?.complete;
  const message = failures
    .map((f) =>
      describeShaderFailure(
        model,
        f.stage,
        f.log,
        original,
        complete ? { lineOffset: f.offset, version: complete.version } : undefined,
      ),
    )
    .join('\n\n');
  const first = failures[0] as (typeof failures)[number];
  // Each problem where the student reads it: a syntax error at the end of the unfinished statement, a link error on
  // the declarations it names in both stages, a warning repeated by the driver once.
  const problems = withoutRepeats(
    failures.flatMap((f) =>
      f.stage === 'link'
        ? linkProblems(f.log, original)
        : placeSyntaxErrors(logProblems(f.stage, f.log, complete ? f.offset : 0), original),
    ),
  );
  return new ShaderCompileError(model, first.stage, failures.map((f) => f.log.trim()).join('\n'), message, problems);
}
