// Proves that the bindings a lab takes from an opened hand-in are the hand-in's (with a config: its bindings.json
// alone; without: the course's names its sources use, bindings.json over them), never a starter name it does not use.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { openedBindings } from '../../../packages/shading-viewports/src/lab/handIn/submission/openedBindings';

const FOLDER = 'tests/fixtures/submissions/cs360-m0nil';
const read = (name: string) => readFileSync(join(FOLDER, name), 'utf8');
const COURSE = JSON.parse(readFileSync('shaders/starters/course/bindings.json', 'utf8'));
const own = JSON.parse(read('bindings.json'));
const sources = Object.fromEntries(
  ['flat', 'gouraud', 'phong'].map((m) => [
    m,
    { vertexShader: read(`${m}.vert.glsl`), fragmentShader: read(`${m}.frag.glsl`) },
  ]),
);

describe('openedBindings', () => {
  it('with a config: the hand-in’s bindings.json as it is', () => {
    expect(openedBindings(own, sources, null)).toBe(own);
  });
  it('without: the course names the sources use, and bindings.json over them; no uKa, no uNormalMatrix', () => {
    const bindings = openedBindings(own, sources, COURSE);
    expect(bindings).toEqual({
      attributes: { aPosition: 'position', ...(/\baNormal\b/.test(JSON.stringify(sources)) && { aNormal: 'normal' }) },
      uniforms: { uMMatrix: 'modelMatrix', uVMatrix: 'viewMatrix', uPMatrix: 'projectionMatrix', ...own.uniforms },
    });
  });
});
