// Proves that problems are data made where they are found: a binding problem names its attribute or uniform and is
// placed on the line of the student's text that declares it, a compile error carries the driver's lines, and the
// editor's marks and the lab's `compile` event are read from those fields, not from the sentences (a reworded message
// leaves every mark where it was); a missing ';' is marked where the statement ends, a link error on the declarations
// in both stages, a warning as a warning. The driver logs here are Chromium's (ANGLE on SwiftShader), copied; it
// compiles no GLSL (tests/visual/lab.spec.ts marks real driver errors in the editor).
import { describe, expect, it } from 'vitest';
import { problem, type Problem } from '../../packages/shading-viewports/src/core/Problem';
import { checkBindings as checkConfigBindings } from '../../packages/shading-viewports/src/grading/checkBindings';
import { PROP_TABLE } from '../../packages/shading-viewports/src/props/propTable';
import { compileMarks } from '../../packages/shading-viewports/src/lab/editor/compileMarks';
import { describeFailure } from '../../packages/shading-viewports/src/lab/run/compileEvent';
import { checkBindings, type ActiveVariable } from '../../packages/shading-viewports/src/programs/checkBindings';
import { declarationLine, placeByName } from '../../packages/shading-viewports/src/programs/placeProblems';
import { ShaderBindingError } from '../../packages/shading-viewports/src/programs/ShaderBindingError';
import { ShaderCompileError } from '../../packages/shading-viewports/src/programs/ShaderCompileError';
import { logProblems } from '../../packages/shading-viewports/src/programs/studentShaders';
import {
  linkProblems,
  placeSyntaxErrors,
  withoutRepeats,
} from '../../packages/shading-viewports/src/programs/placeCompileProblems';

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

describe('driver problems placed where the student reads them', () => {
  const FRAGMENT_BODY = [
    'out vec4 fragColor;', // 1
    'void main() {', // 2
    '  float a = 1.0 // the ; is missing', // 3
    '', // 4
    '  vec3 b = vec3(a);', // 5
    '  fragColor = vec4(b, 1.0);', // 6
    '}', // 7
  ].join('\n');

  it('marks a syntax error reported at the next token on the unfinished statement, the driver’s line kept', () => {
    const sources = { vertexShader: '', fragmentShader: FRAGMENT_BODY };
    const [placed] = placeSyntaxErrors(logProblems('fragment', "ERROR: 0:5: 'vec3' : syntax error\n"), sources);
    expect(placed).toMatchObject({ kind: 'compile', stage: 'fragment', line: 3, reportedLine: 5 });
    expect(placed!.message).toMatch(/^'vec3' : syntax error: the driver stopped at 'vec3' on line 5; /);
    // A syntax error inside a line, or after a finished statement, stays on the driver's line.
    const inside = "ERROR: 0:6: ';' : syntax error\n";
    expect(placeSyntaxErrors(logProblems('fragment', inside), sources)[0]!.line).toBe(6);
    const finished = { vertexShader: '', fragmentShader: FRAGMENT_BODY.replace('1.0 // the', '1.0; // the') };
    const after = placeSyntaxErrors(logProblems('fragment', "ERROR: 0:5: 'vec3' : syntax error\n"), finished);
    expect(after[0]).toMatchObject({ line: 5 });
    expect(after[0]!.reportedLine).toBeUndefined();
  });

  it('marks a varying named differently in the two stages on its declarations in both stages', () => {
    const sources = {
      vertexShader: 'in vec3 position;\nout vec3 vNormalEye;\nvoid main() { vNormalEye = position; }',
      fragmentShader: 'precision highp float;\nuniform vec3 uKd;\nin vec3 vNormal;\nout vec4 c;\nvoid main() {}',
    };
    const found = linkProblems('FRAGMENT varying vNormal does not match any VERTEX varying\n', sources);
    expect(found.map((p) => [p.kind, p.stage, p.line, p.name])).toEqual([
      ['link', 'fragment', 3, 'vNormal'],
      ['link', 'vertex', 2, 'vNormalEye'],
    ]);
    expect(found[0]!.message).toBe('FRAGMENT varying vNormal does not match any VERTEX varying');
    expect(found[1]!.message).toMatch(/^vNormalEye: the vertex shader writes it, and no fragment input has its name/);
    // A uniform of different precisions is marked in both stages; a log that names nothing declared has no line.
    const both = { vertexShader: 'uniform mediump mat4 uV;\n', fragmentShader: 'x\nuniform highp mat4 uV;\n' };
    const precision = "Precisions of uniform 'uV' differ between VERTEX and FRAGMENT shaders.";
    expect(linkProblems(precision, both).map((p) => [p.stage, p.line])).toEqual([
      ['vertex', 1],
      ['fragment', 2],
    ]);
    expect(linkProblems('Something else went wrong', sources)).toEqual([
      { kind: 'link', stage: null, line: null, name: null, message: 'Something else went wrong', severity: 'error' },
    ]);
  });

  it('keeps a warning said three times once, as a warning', () => {
    const log =
      "WARNING: 0:5: 'normalize' : operation result is undefined for the values passed in\n".repeat(3) +
      "ERROR: 0:6: 'nope' : undeclared identifier\n";
    expect(withoutRepeats(logProblems('fragment', log)).map((p) => [p.line, p.severity])).toEqual([
      [5, 'warning'],
      [6, 'error'],
    ]);
  });
});

describe('config binding problems as data', () => {
  it('names each mistake by its key path, with the shaders prop’s own sentence and no renamed prefix', () => {
    const input = { uniforms: { uKa: 'ambiant', uKd: 'diffuse' }, attributes: { aPos: [1, 2, 3, 4, 5] }, extra: 1 };
    const { bindings, problems } = checkConfigBindings('alice/bindings.json', input);
    expect(bindings).toBeNull();
    expect(problems.map((p) => [p.kind, p.name])).toEqual([
      ['config', 'bindings'],
      ['config', 'bindings.attributes.aPos'],
      ['config', 'bindings.uniforms.uKa'],
    ]);
    // The same sentences the `shaders` prop gives for a program's bindings, each under the file it is in.
    const errors: string[] = [];
    PROP_TABLE.shaders.resolve({ phong: { vertexShader: 'x', fragmentShader: 'x', bindings: input } }, errors);
    expect(problems.map((p) => p.message)).toEqual(
      errors.map((e) => `alice/bindings.json: ${e.slice('shaders.phong.'.length)}`),
    );
    // Without a file to name (the lab's share link), the sentence starts with the key path.
    expect(checkConfigBindings(null, input).problems[2]!.message).toMatch(
      /^bindings\.uniforms\.uKa is "ambiant"; use /,
    );
    expect(checkConfigBindings(null, { uniforms: { uKd: 'diffuse' } })).toEqual({
      bindings: { uniforms: { uKd: 'diffuse' } },
      problems: [],
    });
  });
});
