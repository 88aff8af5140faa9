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
