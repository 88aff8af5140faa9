// Proves that the `debug` and `shaders` props are read as documented: all views off by default, each bad entry named
// in a sentence and left out while the good ones are kept. It does not render anything.
import { describe, expect, it } from 'vitest';
import { resolveProps } from '../../packages/shading-viewports/src/props/resolveProps';
import { PROP_TABLE } from '../../packages/shading-viewports/src/props/propTable';

const OFF = { normals: false, wireframe: false, light: false };
const SHADER = {
  vertexShader: 'void main() { gl_Position = vec4(position, 1.0); }',
  fragmentShader: 'out vec4 c; void main() { c = vec4(1.0); }',
};

describe('debug prop', () => {
  it('is off for every model by default', () => {
    const { resolved, errors } = resolveProps({});
    expect(errors).toEqual([]);
    expect(resolved.debug).toEqual({ flat: OFF, gouraud: OFF, phong: OFF, 'blinn-phong': OFF });
  });
  it('turns on the views it names, per model', () => {
    const { resolved, errors } = resolveProps({
      debug: { phong: { normals: true, light: true }, flat: { wireframe: true, normals: false } },
    });
    expect(errors).toEqual([]);
    expect(resolved.debug.phong).toEqual({ normals: true, wireframe: false, light: true });
    expect(resolved.debug.flat).toEqual({ normals: false, wireframe: true, light: false });
    expect(resolved.debug.gouraud).toEqual(OFF);
  });
  it('names each bad entry and keeps the good ones', () => {
    const { resolved, errors } = resolveProps({
      debug: { toon: { normals: true }, gouraud: { normal: true, wireframe: 'yes', light: true }, phong: true },
    });
    expect(errors).toEqual([
      `debug: unknown shading model "toon"; use 'flat', 'gouraud', 'phong', 'blinn-phong'`,
      'debug.gouraud.normal is not a debug view; use normals, wireframe, light',
      'debug.gouraud.wireframe must be true or false, got "yes"',
      'debug.phong must be { normals?, wireframe?, light? } with true or false, got true',
    ]);
    expect(resolved.debug.gouraud).toEqual({ normals: false, wireframe: false, light: true });
    expect(resolved.debug.phong).toEqual(OFF);
  });
  it('refuses what is not an object', () => {
    for (const bad of [true, 'normals', ['phong'], null]) {
      const { resolved, errors } = resolveProps({ debug: bad });
      expect(errors[0]).toMatch(/^debug must be an object such as \{ phong: \{ normals: true/);
      expect(resolved.debug.phong).toEqual(OFF);
    }
  });
  it('gives the panel one checkbox per model and view, each reading and writing its own view', () => {
    const { resolved } = resolveProps({ debug: { gouraud: { wireframe: true } } });
    const inputs = PROP_TABLE.debug.panel ?? [];
    expect(inputs.map((input) => input.key)).toHaveLength(12);
    const read = Object.fromEntries(inputs.map((input) => [input.key, input.read(resolved.debug)]));
    expect(read.gouraudWireframe).toBe(true);
    expect(read.phongNormals).toBe(false);
    const phongNormals = inputs.find((input) => input.key === 'phongNormals');
    const next = phongNormals?.write(resolved.debug, true);
    expect(next?.phong).toEqual({ normals: true, wireframe: false, light: false });
    expect(next?.gouraud).toEqual({ normals: false, wireframe: true, light: false });
    expect(phongNormals?.write(next ?? resolved.debug, true)).toBeUndefined();
  });
});

describe('shaders prop', () => {
  it('is empty by default: every model uses the built-in shaders', () => {
    expect(resolveProps({}).resolved.shaders).toEqual({});
  });
  it('keeps the pairs it is given', () => {
    const { resolved, errors } = resolveProps({ shaders: { phong: SHADER } });
    expect(errors).toEqual([]);
    expect(resolved.shaders).toEqual({ phong: SHADER });
  });
  it('names each bad entry; a model with a bad entry keeps the built-in shaders', () => {
    const { resolved, errors } = resolveProps({
      shaders: {
        phong: { vertexShader: SHADER.vertexShader },
        gouraud: { ...SHADER, uniforms: {} },
        toon: SHADER,
        flat: 'void main() {}',
      },
    });
    expect(errors).toEqual([
      'shaders.phong.fragmentShader must be a non-empty string of GLSL, got undefined; phong keeps the built-in shaders',
      'shaders.gouraud: unknown key "uniforms"; only vertexShader, fragmentShader and bindings are read',
      `shaders: unknown shading model "toon"; use 'flat', 'gouraud', 'phong', 'blinn-phong'`,
      'shaders.flat must be { vertexShader, fragmentShader } (two strings of GLSL), got "void main() {}"',
    ]);
    expect(resolved.shaders).toEqual({ gouraud: SHADER });
  });
  it('refuses empty source and what is not an object', () => {
    expect(
      resolveProps({ shaders: { phong: { vertexShader: '  ', fragmentShader: SHADER.fragmentShader } } }).errors[0],
    ).toMatch(/shaders\.phong\.vertexShader must be a non-empty string/);
    expect(resolveProps({ shaders: 'phong.glsl' }).errors[0]).toMatch(
      /^shaders must be an object such as \{ phong: \{ vertexShader, fragmentShader \} \}/,
    );
  });
});
