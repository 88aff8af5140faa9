import { INCLUDES } from './shaderSources';
import { SHADING_MODEL_LABELS, type ShadingModel } from '../models/shadingModels';
import type { ShaderBindings } from '../props/bindingVocabulary';
import type { ShaderPair } from '../props/shadersProp';
import type { DeclaredVersion } from './completeProgram';
import { problem, type Problem } from '../core/Problem';

export type { StudentProgram, StudentShaders } from '../props/shadersProp';

/**
 * A student program as handed to the material. A shader body has our includes resolved and `#line` directives keeping
 * the user's numbering; a complete program is the user's text with its `#version` line blanked (three writes it).
 */
export type PreparedShader = ShaderPair & {
  /** The sources the user wrote, for the excerpts of an error message. */
  original: ShaderPair;
  /** For a complete program, the version three must declare; null for a shader body (three's ShaderMaterial prefix). */
  complete: { version: DeclaredVersion } | null;
  /** The program's bindings, if any. */
  bindings?: ShaderBindings;
};

/** The GLSL source-string number of each include: 0 is the user's own file, 1… our include files in this order. */
export const INCLUDE_NAMES: readonly string[] = Object.keys(INCLUDES);

/** The prop name of a stage's source. */
export function stageName(stage: 'vertex' | 'fragment'): 'vertexShader' | 'fragmentShader' {
  return stage === 'vertex' ? 'vertexShader' : 'fragmentShader';
}

const LOG_LINE = /^(ERROR|WARNING):\s*(\d+):(\d+):\s*(.*)$/;

/** The lines around `line` (1-based) of `source`, numbered, the line itself marked with `>`. */
export function sourceExcerpt(source: string, line: number, around = 1): string {
  const lines = source.split('\n');
  const first = Math.max(1, line - around);
  const last = Math.min(lines.length, line + around);
  const width = String(last).length;
  const out: string[] = [];
  for (let n = first; n <= last; n++)
    out.push(`${n === line ? '>' : ' '} ${String(n).padStart(width)} | ${lines[n - 1] ?? ''}`);
  return out.join('\n');
}

// ANGLE and most drivers write "ERROR: 0:12: message"; Mesa (Firefox and WebKit on Linux) writes "0:12(5): error: message".
const MARK_LINE = [
  /^(?<severity>ERROR|WARNING):\s*(?<file>\d+):(?<line>\d+):\s*(?<text>.*)$/,
  /^(?<file>\d+):(?<line>\d+)\(\d+\):\s*(?<severity>error|warning):\s*(?<text>.*)$/,
];

/**
 * The problems a driver log of `stage` gives on the user's own source (source string 0), one per entry, their line
 * numbers moved back by `offset` (the lines put in front of a complete program); entries in our include files and
 * lines of no entry are left out. A `WARNING` entry is a problem of severity `warning`.
 */
export function logProblems(stage: 'vertex' | 'fragment', log: string, offset = 0): Problem[] {
  const problems: Problem[] = [];
  for (const entry of log.split('\n')) {
    const found = MARK_LINE.map((pattern) => pattern.exec(entry.trim())?.groups).find((groups) => groups);
    if (!found || Number(found.file) !== 0) continue;
    problems.push(
      problem('compile', (found.text ?? '').trim(), {
        stage,
        line: Math.max(1, Number(found.line) - offset),
        severity: found.severity?.toLowerCase() === 'warning' ? 'warning' : 'error',
      }),
    );
  }
  return problems;
}

/**
 * A driver log with the line numbers of source string 0 moved back by `offset`: a complete program is compiled with
 * three's `#version` and `#define SHADER_*` lines in front, so the driver counts `offset` lines more than the user wrote.
 */
export function shiftLogLines(log: string, offset: number): string {
  if (offset === 0) return log;
  const shift = (_all: string, head: string, line: string) => `${head}${Math.max(1, Number(line) - offset)}`;
  return log
    .replace(/^(\s*(?:ERROR|WARNING):\s*0:)(\d+)(?=:)/gm, shift)
    .replace(/^(\s*0:)(\d+)(?=\(\d+\):\s*(?:error|warning))/gm, shift);
}

/**
 * The message a failed student shader shows in its viewport: what failed, the driver's log (its line numbers are the
 * user's, thanks to the `#line` directives of a shader body, or moved back by `lineOffset` for a complete program),
 * and the lines each error points at.
 */
export function describeShaderFailure(
  model: ShadingModel,
  stage: 'vertex' | 'fragment' | 'link',
  rawLog: string,
  original: ShaderPair,
  complete?: { lineOffset: number; version: DeclaredVersion },
): string {
  const log = shiftLogLines(rawLog, complete?.lineOffset ?? 0);
  const what =
    stage === 'link' ? 'the vertex and fragment shaders did not link' : `your ${stageName(stage)} did not compile`;
  const parts = [`${SHADING_MODEL_LABELS[model]} shading: ${what}.`, log.trim() || '(the driver gave no log)'];
  if (stage !== 'link') {
    const excerpts: string[] = [];
    const seen = new Set<string>();
    for (const entry of log.split('\n')) {
      const match = LOG_LINE.exec(entry.trim());
      if (!match) continue;
      const file = Number(match[2]);
      const line = Number(match[3]);
      const key = `${file}:${line}`;
      if (seen.has(key) || excerpts.length >= 5) continue;
      seen.add(key);
      const name = file === 0 ? stageName(stage) : INCLUDE_NAMES[file - 1];
      const source = file === 0 ? original[stageName(stage)] : INCLUDES[name ?? ''];
      if (name === undefined || source === undefined) continue;
      excerpts.push(`${name}, line ${line}:\n${sourceExcerpt(source, line)}`);
    }
    if (excerpts.length > 0) parts.push(excerpts.join('\n\n'));
    if (complete && complete.version !== '300 es' && /\b(?:dFdx|dFdy|fwidth|GL_OES_standard_derivatives)\b/.test(log)) {
      parts.push(
        'This program is GLSL ES 1.00, to which WebGL2 offers no derivatives (dFdx, dFdy, fwidth); write it in GLSL ES 3.00 (#version 300 es) to use them.',
      );
    }
    if (complete) parts.push(`(In "ERROR: 0:n", n is the line of your ${stageName(stage)}.)`);
    else
      parts.push(
        `(In "ERROR: s:n", n is the line and s the file: 0 = your ${stageName(stage)}, ${INCLUDE_NAMES.map((n, i) => `${i + 1} = ${n}`).join(', ')}.)`,
      );
  }
  return parts.join('\n\n');
}
