import { logProblems } from '../../programs/studentShaders';
import { probeContext } from '../bindings/probeContext';
import type { CompileMark } from '../editor/compileMarks';

const found = new WeakMap<object, CompileMark[]>();
let compiles = 0;

/**
 * The driver's warnings on a program that compiled and linked (`'normalize' : operation result is undefined`): each
 * stage compiled alone as the student wrote it, its `WARNING` entries on the student's own lines. A program that
 * compiles only with the package's prefix (a shader body of three's names, no `#version`) gives none: its lines would
 * not be the student's. Kept per program object: a program is compiled here once.
 */
export function compileWarnings(program: { vertexShader: string; fragmentShader: string }): CompileMark[] {
  const known = found.get(program);
  if (known) return known;
  const gl = probeContext();
  const marks: CompileMark[] = [];
  if (gl)
    for (const [stage, type, source] of [
      ['vertex', gl.VERTEX_SHADER, program.vertexShader],
      ['fragment', gl.FRAGMENT_SHADER, program.fragmentShader],
    ] as const) {
      if (!/^\s*#version/.test(source)) continue;
      const shader = gl.createShader(type);
      if (!shader) continue;
      // A line of its own at the end: the browser's cache of compiled shaders answers a source it has seen (the
      // bindings table compiles the same text) with no log at all.
      gl.shaderSource(shader, `${source}\n// warnings ${++compiles}\n`);
      gl.compileShader(shader);
      const log = gl.getShaderInfoLog(shader) ?? '';
      gl.deleteShader(shader);
      for (const p of logProblems(stage, log))
        if (p.severity === 'warning' && p.line !== null)
          marks.push({ stage, line: p.line, message: p.message, severity: 'warning' });
    }
  found.set(program, marks);
  return marks;
}
