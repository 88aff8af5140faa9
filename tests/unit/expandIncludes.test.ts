// Proves the package's one `#include "name"` resolution (programs/expandIncludes.ts), used by our shader files, a
// student's shader body and a hand-in's own files: nested includes put in place, `#line` numbering when asked, three's
// `#include <chunk>` untouched, and one problem (kind `include`, on the line of the source that leads to it) for a loop,
// a chain deeper than the one limit, a missing name and a name that breaks the rule. It compiles no GLSL.
import { describe, expect, it } from 'vitest';
import {
  expandIncludes,
  MAX_INCLUDE_DEPTH,
  type IncludeOptions,
} from '../../packages/shading-viewports/src/programs/expandIncludes';
import { prepareStudentShader } from '../../packages/shading-viewports/src/programs/prepareStudentShader';
import { ShaderCompileError } from '../../packages/shading-viewports/src/programs/ShaderCompileError';

const files = (table: Record<string, string>): IncludeOptions['read'] => {
  return (name) => (table[name] === undefined ? undefined : { id: name, text: table[name] as string });
};
const problemOf = (source: string, options: IncludeOptions) => {
  const expanded = expandIncludes(source, options);
  if (!('problem' in expanded)) throw new Error(`expected a problem, got ${JSON.stringify(expanded.text)}`);
  return expanded.problem;
};

describe('expandIncludes', () => {
  it('puts nested includes in place and leaves three’s chunks and other lines alone', () => {
    const read = files({ 'a.glsl': 'A1\n#include "b.glsl"\nA3', 'b.glsl': 'B' });
    expect(expandIncludes('x\n  #include "a.glsl"  \n#include <common>\ny', { read })).toEqual({
      text: 'x\nA1\nB\nA3\n#include <common>\ny',
    });
  });

  it('numbers included lines as their own source strings with #line, and gives the next line its number back', () => {
    const read = files({ 'a.glsl': 'A', 'b.glsl': 'B' });
    const sourceNumber = (file: { id: string }) => (file.id === 'a.glsl' ? 1 : 2);
    expect(expandIncludes('x\n#include "a.glsl"\ny\n#include "b.glsl"', { read, sourceNumber })).toEqual({
      text: 'x\n#line 1 1\nA\n#line 3 0\ny\n#line 1 2\nB\n#line 5 0',
    });
  });

  it('finds a loop, naming the chain, on the line of the source that starts it', () => {
    const read = files({ 'a.glsl': '#include "b.glsl"', 'b.glsl': 'b\n#include "a.glsl"' });
    expect(problemOf('one\ntwo\n#include "a.glsl"', { read, stage: 'fragment' })).toEqual({
      kind: 'include',
      stage: 'fragment',
      line: 3,
      name: 'a.glsl',
      message: 'includes loop back to "a.glsl" (a.glsl → b.glsl → a.glsl)',
      severity: 'error',
    });
    // A file that includes the source itself is a loop too, when the source says which file it is.
    const back = files({ 'lib.glsl': '#include "main.glsl"', 'main.glsl': 'never read' });
    expect(problemOf('#include "lib.glsl"', { read: back, self: 'main.glsl' }).message).toBe(
      'includes loop back to "main.glsl" (main.glsl → lib.glsl → main.glsl)',
    );
  });

  it(`stops a chain deeper than ${MAX_INCLUDE_DEPTH} includes, and follows one exactly that deep`, () => {
    const chain = (length: number) =>
      files(
        Object.fromEntries(
          Array.from({ length }, (_, i) => [`f${i + 1}.glsl`, i + 1 < length ? `#include "f${i + 2}.glsl"` : 'end']),
        ),
      );
    expect(expandIncludes('#include "f1.glsl"', { read: chain(MAX_INCLUDE_DEPTH) })).toEqual({ text: 'end' });
    const deep = problemOf('\n#include "f1.glsl"', { read: chain(MAX_INCLUDE_DEPTH + 1) });
    expect(deep).toMatchObject({ kind: 'include', line: 2, name: `f${MAX_INCLUDE_DEPTH + 1}.glsl` });
    expect(deep.message).toMatch(new RegExp(`^includes nested more than ${MAX_INCLUDE_DEPTH} deep \\(f1\\.glsl → `));
  });

  it('says a missing name is unknown, or keeps its line when asked to', () => {
    const read = files({ 'a.glsl': '#include "gone.glsl"' });
    expect(problemOf('x\n#include "a.glsl"', { read })).toMatchObject({
      line: 2,
      name: 'gone.glsl',
      message: 'unknown include "gone.glsl"',
    });
    expect(expandIncludes('#include "a.glsl"', { read, unknown: 'keep' })).toEqual({ text: '#include "gone.glsl"' });
  });

  it('holds every name to one rule: relative parts of letters, digits, _, - and ., joined by /', () => {
    const read = files({ 'lib/light-2.glsl': 'L', 'a b.glsl': 'never' });
    expect(expandIncludes('#include "lib/light-2.glsl"', { read })).toEqual({ text: 'L' });
    for (const name of ['a b.glsl', '/etc/passwd', 'lib\\\\x.glsl', '', 'lib//x.glsl']) {
      expect(problemOf(`#include "${name}"`, { read, unknown: 'keep' }), name).toMatchObject({
        line: 1,
        name,
        message: `"${name}" is not an include's name (letters, digits, _, - and . in parts joined by /)`,
      });
    }
  });

  it('is what a student’s shader body goes through: the problem is the error’s, marked on its line', () => {
    const failed = prepareStudentShader('phong', {
      vertexShader: 'void main() {}',
      fragmentShader: 'out vec4 c;\n#include "light.glsl"\n#include "not here.glsl"\nvoid main() {}',
    }) as ShaderCompileError;
    expect(failed).toBeInstanceOf(ShaderCompileError);
    expect(failed.stage).toBe('include');
    expect(failed.problems).toEqual([
      expect.objectContaining({ kind: 'include', stage: 'fragment', line: 3, name: 'not here.glsl' }),
    ]);
    expect(failed.marks).toEqual([expect.objectContaining({ stage: 'fragment', line: 3 })]);
  });
});
