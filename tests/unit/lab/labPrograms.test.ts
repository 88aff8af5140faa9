// Proves that the lab hands its viewports the student's own program only: a vertex or fragment source that is empty,
// whitespace or comments becomes one `#error` line saying so (a compile error the lab shows, with no verdict), never
// an empty string that the `shaders` prop would replace with the package's own shaders; and that an unchanged program
// keeps its object (it is not compiled again). It does not compile anything (tests/visual/lab.spec.ts draws).
import { describe, expect, it } from 'vitest';
import { programsOf } from '../../../packages/shading-viewports/src/lab/run/labPrograms';
import { ownSource } from '../../../packages/shading-viewports/src/programs/emptySource';

const state = (fragmentShader: string) => ({
  models: ['phong' as const],
  bindings: { attributes: {}, uniforms: {} },
  sources: { phong: { vertexShader: 'void main() { gl_Position = vec4(0.0); }', fragmentShader } },
});

describe("the lab's programs", () => {
  it('gives a source of no code as an #error line that names what it holds', () => {
    expect(programsOf(state(''), null, {}).phong?.fragmentShader).toBe(
      '#error the fragment shader is empty: no program of yours to draw\n',
    );
    expect(programsOf(state('  \n'), null, {}).phong?.fragmentShader).toBe(
      '#error the fragment shader holds only whitespace: no program of yours to draw\n',
    );
    expect(programsOf(state('// TODO: Phong\n'), null, {}).phong?.fragmentShader).toBe(
      '#error the fragment shader holds only comments: no program of yours to draw\n',
    );
    expect(ownSource('void main() {}', 'vertex')).toBe('void main() {}');
    // After the other stage's #version line: a version mismatch would hide the reason.
    expect(ownSource('', 'fragment', '#version 300 es\nin vec3 aPosition;')).toBe(
      '#version 300 es\n#error the fragment shader is empty: no program of yours to draw\n',
    );
  });

  it('keeps the object of an unchanged program, an empty one too', () => {
    for (const text of ['void main() {}', '']) {
      const first = programsOf(state(text), null, {});
      expect(programsOf(state(text), null, first).phong).toBe(first.phong);
    }
  });
});
