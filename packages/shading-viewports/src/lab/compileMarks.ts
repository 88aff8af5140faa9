import type { ShaderCompileError } from '../programs/ShaderCompileError';
import type { LabSources } from './LabState';

/** A line of a model's source an error points at. */
export interface CompileMark {
  stage: 'vertex' | 'fragment';
  line: number;
  message: string;
}

const NAMED = /\b(?:uniform|attribute)\s+\w+\s+(\w+)/;

/** The line (1-based) of `source` that declares `name` as an attribute, `in` or uniform; 0 when none does. */
function declarationLine(source: string, name: string): number {
  const declares = new RegExp(`^\\s*(?:(?:layout\\s*\\([^)]*\\)\\s*)?(?:in|attribute|uniform)\\b[^;]*\\b${name}\\b)`);
  const index = source.split('\n').findIndex((line) => declares.test(line));
  return index + 1;
}

/**
 * Where an error of the student's program goes in the editor: the driver's lines (already counted in the student's
 * own text), and for a binding problem the line that declares the name it is about.
 */
export function compileMarks(error: ShaderCompileError, sources: LabSources | undefined): CompileMark[] {
  if (error.stage !== 'binding' || !sources) return [...error.marks];
  const marks: CompileMark[] = [];
  for (const problem of error.log.split('\n')) {
    const name = NAMED.exec(problem)?.[1];
    if (!name) continue;
    for (const stage of ['vertex', 'fragment'] as const) {
      const line = declarationLine(stage === 'vertex' ? sources.vertexShader : sources.fragmentShader, name);
      if (line > 0) {
        marks.push({ stage, line, message: problem });
        break;
      }
    }
  }
  return marks;
}

/** The errors of a `compile` event: each mark with its line, or the error as a whole (a link error) without one. */
export function describeFailure(
  error: ShaderCompileError,
): { stage: ShaderCompileError['stage']; line: number | null; message: string }[] {
  if (error.marks.length > 0)
    return error.marks.map((mark) => ({ stage: mark.stage, line: mark.line, message: mark.message }));
  return [{ stage: error.stage, line: null, message: error.message }];
}
