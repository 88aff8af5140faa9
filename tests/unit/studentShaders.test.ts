// Proves that student shaders get our includes with their own line numbers kept (checked by counting lines as the
// GLSL preprocessor does with #line), that an unknown include fails with a sentence, and what an error message holds.
// It does not compile GLSL (the Playwright suite does, and checks the driver's numbers).
import { describe, expect, it } from 'vitest';
import { ShaderCompileError } from '../../packages/shading-viewports/src/programs/ShaderCompileError';
import { INCLUDES } from '../../packages/shading-viewports/src/programs/shaderSources';
import {
  describeShaderFailure,
  INCLUDE_NAMES,
  logProblems,
  sourceExcerpt,
} from '../../packages/shading-viewports/src/programs/studentShaders';
import {
  prepareStudentShader,
  resolveIncludesKeepingLines,
} from '../../packages/shading-viewports/src/programs/prepareStudentShader';

/** Each output line with the (source string, line) a GLSL ES 3.00 compiler gives it: `#line L S` numbers the next line L. */
function numbered(source: string): { text: string; file: number; line: number }[] {
  let file = 0;
  let line = 1;
  const out: { text: string; file: number; line: number }[] = [];
  for (const text of source.split('\n')) {
    const directive = /^#line (\d+)(?: (\d+))?$/.exec(text);
    if (directive) {
      line = Number(directive[1]);
      if (directive[2] !== undefined) file = Number(directive[2]);
      continue;
    }
    out.push({ text, file, line });
    line++;
  }
  return out;
}

const STUDENT = [
  '// my shader',
  '#include "lighting.glsl"',
  '#include "light.glsl"',
  'in vec3 vN;',
  'out vec4 fragColor;',
  'void main() {',
  '  fragColor = vec4(1.0);',
  '}',
].join('\n');

describe('student shaders', () => {
  it('resolves our includes and keeps every line of the user numbered as written', () => {
    const prepared = prepareStudentShader('phong', { vertexShader: 'void main() {}', fragmentShader: STUDENT });
    if (prepared instanceof ShaderCompileError) throw prepared;
    expect(prepared.fragmentShader).not.toMatch(/#include/);
    expect(prepared.fragmentShader).toContain('vec3 phongLighting(vec3 N, vec3 positionEye, vec3 lightEye)');
    const lines = numbered(prepared.fragmentShader);
    STUDENT.split('\n').forEach((text, i) => {
      if (text.startsWith('#include')) return;
      expect(
        lines.find((l) => l.text === text && l.file === 0),
        text,
      ).toMatchObject({ line: i + 1 });
    });
    // Included lines count as lines of their own file, numbered from 1.
    const lighting = INCLUDES['lighting.glsl']!.split('\n');
    const declared = lighting.findIndex((l) => l.startsWith('uniform vec3 uAmbient'));
    expect(lines.find((l) => l.text === lighting[declared])).toEqual({
      text: lighting[declared],
      file: INCLUDE_NAMES.indexOf('lighting.glsl') + 1,
      line: declared + 1,
    });
    expect(prepared.original.fragmentShader).toBe(STUDENT);
  });
  it('numbers the includes 1, 2, … in a fixed order', () => {
    expect(INCLUDE_NAMES).toEqual([
      'blinn-phong-lighting.glsl',
      'light.glsl',
      'lighting.glsl',
      'normal.glsl',
      'point.glsl',
    ]);
    expect(resolveIncludesKeepingLines('#include "point.glsl"\nx')).toMatch(/^#line 1 5\n[\s\S]*\n#line 2 0\nx$/);
  });
  it('fails at once on an unknown include, naming the stage, the line and the includes there are', () => {
    const failed = prepareStudentShader('gouraud', {
      vertexShader: 'void main() {}\n#include "lightning.glsl"',
      fragmentShader: 'void main() {}',
    });
    expect(failed).toBeInstanceOf(ShaderCompileError);
    const error = failed as ShaderCompileError;
    expect(error.code).toBe('SHADER_COMPILE');
    expect(error.stage).toBe('include');
    expect(error.model).toBe('gouraud');
    expect(error.message).toBe(
      'Gouraud shading: your vertexShader line 2: unknown include "lightning.glsl"; the includes are "blinn-phong-lighting.glsl", "light.glsl", "lighting.glsl", "normal.glsl", "point.glsl"',
    );
  });
  it('a compile message holds the driver log and the lines it points at, in the user file or an include', () => {
    const log = "ERROR: 0:7: 'colour' : undeclared identifier\nERROR: 3:14: 'x' : something in an include\n";
    const message = describeShaderFailure('phong', 'fragment', log, { vertexShader: '', fragmentShader: STUDENT });
    expect(message).toContain('Phong shading: your fragmentShader did not compile.');
    expect(message).toContain("ERROR: 0:7: 'colour' : undeclared identifier");
    expect(message).toContain('fragmentShader, line 7:\n  6 | void main() {\n> 7 |   fragColor = vec4(1.0);\n  8 | }');
    expect(message).toContain('\n\nlighting.glsl, line 14:');
    expect(message).toContain(
      '0 = your fragmentShader, 1 = blinn-phong-lighting.glsl, 2 = light.glsl, 3 = lighting.glsl',
    );
  });
  it('a link message holds the program log', () => {
    const message = describeShaderFailure('flat', 'link', 'Varying vX not written\n', {
      vertexShader: '',
      fragmentShader: '',
    });
    expect(message).toBe('Flat shading: the vertex and fragment shaders did not link.\n\nVarying vX not written');
  });
  it('numbers excerpts with aligned widths and marks the line', () => {
    const source = Array.from({ length: 12 }, (_, i) => `line${i + 1}`).join('\n');
    expect(sourceExcerpt(source, 10)).toBe('   9 | line9\n> 10 | line10\n  11 | line11');
    expect(sourceExcerpt(source, 1)).toBe('> 1 | line1\n  2 | line2');
  });
});

describe('logProblems: the problems a driver log gives on the user’s source', () => {
  const at = (line: number, message: string, severity = 'error') => ({
    kind: 'compile',
    stage: 'fragment',
    line,
    name: null,
    message,
    severity,
  });
  it('reads ANGLE’s and Mesa’s forms, moves lines back by the prefix, and leaves include files out', () => {
    const angle =
      "ERROR: 0:7: 'fragColr' : undeclared identifier\nERROR: 2:3: 'x' : syntax error\nERROR: 0:9: '' : compilation terminated";
    expect(logProblems('fragment', angle, 2)).toEqual([
      at(5, "'fragColr' : undeclared identifier"),
      at(7, "'' : compilation terminated"),
    ]);
    const mesa = "0:12(5): error: `foo' undeclared\n0:12(5): error: type mismatch";
    expect(logProblems('vertex', mesa, 0).map((m) => [m.stage, m.line])).toEqual([
      ['vertex', 12],
      ['vertex', 12],
    ]);
    expect(logProblems('vertex', 'no line here', 3)).toEqual([]);
  });
  it('keeps a warning a warning, in ANGLE’s form and in Mesa’s', () => {
    const angle =
      "WARNING: 0:4: 'normalize' : operation result is undefined for the values passed in\nERROR: 0:6: 'x' : undeclared identifier";
    expect(logProblems('fragment', angle)).toEqual([
      at(4, "'normalize' : operation result is undefined for the values passed in", 'warning'),
      at(6, "'x' : undeclared identifier"),
    ]);
    expect(logProblems('fragment', "0:3(10): warning: `v' used uninitialized").map((p) => p.severity)).toEqual([
      'warning',
    ]);
  });
});
