// Proves that problems are data made where they are found: a binding problem names its attribute or uniform and is
// placed on the line of the student's text that declares it, a compile error carries the driver's lines, and the
// editor's marks and the lab's `compile` event are read from those fields, not from the sentences (a reworded message
// leaves every mark where it was). It compiles no GLSL (tests/visual/lab.spec.ts marks real driver errors).
import { describe, expect, it } from 'vitest';
import { problem, type Problem } from '../../packages/shading-viewports/src/core/Problem';
import { compileMarks, describeFailure } from '../../packages/shading-viewports/src/lab/editor/compileMarks';
import { checkBindings, type ActiveVariable } from '../../packages/shading-viewports/src/programs/checkBindings';
import { declarationLine, placeByName } from '../../packages/shading-viewports/src/programs/placeProblems';
import { ShaderBindingError } from '../../packages/shading-viewports/src/programs/ShaderBindingError';
import { ShaderCompileError } from '../../packages/shading-viewports/src/programs/ShaderCompileError';
import { logProblems } from '../../packages/shading-viewports/src/programs/studentShaders';

const VERTEX = [
  '#version 300 es', // 1
  'in vec3 aPosition;', // 2
  'layout(location = 1) in vec3 aNormal;', // 3
  'uniform mat4 uMVP;', // 4
  '// uniform vec3 uKa; (a comment, not a declaration)', // 5
  'out vec3 vNormal;', // 6
  'void main() { vNormal = aNormal; gl_Position = uMVP * vec4(aPosition, 1.0); }', // 7
].join('\n');
const FRAGMENT = [
  '#version 300 es', // 1
  'precision mediump float;', // 2
  'uniform vec3 uKd, uKa;', // 3
  'in vec3 vNormal;', // 4
  'out vec4 fragColor;', // 5
  'void main() { fragColor = vec4(uKa + uKd * vNormal.z, 1.0); }', // 6
].join('\n');
const SOURCES = { vertexShader: VERTEX, fragmentShader: FRAGMENT };

const v = (name: string, type: number): ActiveVariable => ({ name, type, size: 1 });
const PROGRAM = {
  attributes: [v('aPosition', 0x8b51), v('aNormal', 0x8b51)],
  uniforms: [v('uMVP', 0x8b5c), v('uKa', 0x8b51), v('uKd', 0x8b51)],
};

describe('binding problems as data', () => {
  const { problems } = checkBindings(
    PROGRAM,
    { attributes: { aPosition: 'position' }, uniforms: { uKd: 'diffuse' } },
    new Set(['position']),
  );

  it('names what each is about, with no line until it is placed', () => {
    expect(problems.map((p) => [p.kind, p.name, p.stage, p.line])).toEqual([
      ['binding', 'aNormal', null, null], // the mesh has no normals in this test
      ['binding', 'uMVP', null, null],
      ['binding', 'uKa', null, null],
    ]);
  });

  it('is placed on the line that declares the name, the vertex stage first, never on a comment', () => {
    const placed = placeByName(problems, SOURCES);
    expect(placed.map((p) => [p.name, p.stage, p.line])).toEqual([
      ['aNormal', 'vertex', 3],
      ['uMVP', 'vertex', 4],
      ['uKa', 'fragment', 3],
    ]);
    expect(declarationLine(FRAGMENT, 'vNormal', ['in'])).toBe(4);
    expect(declarationLine(VERTEX, 'vNormal', ['out'])).toBe(6);
    expect(declarationLine(VERTEX, 'uKa')).toBe(0);
  });

  it('marks the same lines when every sentence is reworded: the marks read the data, not the message', () => {
    const placed = placeByName(problems, SOURCES);
    const reworded = placeByName(
      problems.map((p, i) => ({ ...p, message: `reworded ${i}: no name here` })),
      SOURCES,
    );
    const lines = (list: Problem[]) =>
      compileMarks(new ShaderBindingError('phong', list)).map((m) => [m.stage, m.line]);
    expect(lines(reworded)).toEqual([
      ['vertex', 3],
      ['vertex', 4],
      ['fragment', 3],
    ]);
    expect(lines(reworded)).toEqual(lines(placed));
    expect(compileMarks(new ShaderBindingError('phong', reworded)).map((m) => m.message)).toEqual([
      'reworded 0: no name here',
      'reworded 1: no name here',
      'reworded 2: no name here',
    ]);
  });

  it('keeps the error’s sentences and log as they were, and gives the compile event the data beside them', () => {
    const error = new ShaderBindingError('phong', placeByName(problems, SOURCES));
    expect(error.log.split('\n')).toEqual(problems.map((p) => p.message));
    expect(error.message).toContain(`- ${problems[2]!.message}`);
    expect(describeFailure(error)).toEqual([
      { stage: 'vertex', line: 3, message: problems[0]!.message, kind: 'binding', name: 'aNormal', severity: 'error' },
      { stage: 'vertex', line: 4, message: problems[1]!.message, kind: 'binding', name: 'uMVP', severity: 'error' },
      { stage: 'fragment', line: 3, message: problems[2]!.message, kind: 'binding', name: 'uKa', severity: 'error' },
    ]);
  });
});

describe('compile problems as data', () => {
  it('marks the driver’s lines whatever its sentences say, a warning as a warning', () => {
    const log = "WARNING: 0:2: 'a' : any sentence\nERROR: 0:6: 'b' : another sentence";
    const error = new ShaderCompileError('flat', 'fragment', log, 'Flat shading: …', logProblems('fragment', log));
    expect(compileMarks(error)).toEqual([
      { stage: 'fragment', line: 2, message: "'a' : any sentence", severity: 'warning' },
      { stage: 'fragment', line: 6, message: "'b' : another sentence", severity: 'error' },
    ]);
    expect(error.marks.map((m) => m.line)).toEqual([2, 6]);
  });

  it('gives a link error without a line one entry, with the whole message', () => {
    const error = new ShaderCompileError('flat', 'link', 'L', 'Flat shading: the stages did not link.');
    expect(compileMarks(error)).toEqual([]);
    expect(describeFailure(error)).toEqual([
      {
        stage: 'link',
        line: null,
        message: 'Flat shading: the stages did not link.',
        kind: 'link',
        name: null,
        severity: 'error',
      },
    ]);
    expect(problem('config', 'x').severity).toBe('error');
  });
});
