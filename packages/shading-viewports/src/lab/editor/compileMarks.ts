import type { Problem } from '../../core/Problem';
import type { ShaderCompileError } from '../../programs/ShaderCompileError';

/** A line of a model's source an error (or a driver's warning) points at. */
export interface CompileMark {
  stage: 'vertex' | 'fragment';
  line: number;
  message: string;
  severity: 'error' | 'warning';
}

/**
 * Where an error of the student's program goes in the editor: each of its problems that has a stage and a line (the
 * driver's lines, already counted in the student's own text; a binding problem on the line that declares its name).
 * Read from the problems' data, never from their sentences.
 */
export function compileMarks(error: ShaderCompileError): CompileMark[] {
  return error.problems.flatMap((p) =>
    p.stage !== null && p.line !== null
      ? [{ stage: p.stage, line: p.line, message: p.message, severity: p.severity }]
      : [],
  );
}

/** One error of a `compile` event: where it is (`stage`, `line` or null) and, beside its sentence, the problem's data. */
export interface CompileFailure {
  stage: ShaderCompileError['stage'];
  line: number | null;
  message: string;
  kind: Problem['kind'];
  name: string | null;
  severity: Problem['severity'];
  /** The driver's line, where `line` is another (a syntax error reported at the next statement). */
  reportedLine?: number;
}

/** The errors of a `compile` event: each problem with its line, or the error as a whole (a link error) without one. */
export function describeFailure(error: ShaderCompileError): CompileFailure[] {
  if (error.problems.length > 0)
    return error.problems.map((p) => ({
      stage: p.stage ?? error.stage,
      line: p.line,
      message: p.message,
      kind: p.kind,
      name: p.name,
      severity: p.severity,
      ...(p.reportedLine !== undefined && { reportedLine: p.reportedLine }),
    }));
  const kind = error.stage === 'vertex' || error.stage === 'fragment' ? 'compile' : error.stage;
  return [{ stage: error.stage, line: null, message: error.message, kind, name: null, severity: 'error' }];
}
