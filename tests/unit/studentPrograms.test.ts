// Proves how student programs are read before any GPU sees them: complete programs (a #version line, or GLSL ES 1.00)
// are told from shader bodies and kept as written (only the #version line blanked, for three to write), the bindings
// of the `shaders` prop are validated with sentences, a linked program's attributes and uniforms are matched with its
// bindings (every problem named), bound uniforms get the values of the course's equations in their own GLSL types,
// and a driver log of a complete program is renumbered to the user's lines. It compiles no GLSL
// (tests/visual/studentPrograms.spec.ts does).
import { Matrix3, Matrix4, Object3D, PerspectiveCamera, Quaternion, Vector3, Vector4 } from 'three';
import { describe, expect, it } from 'vitest';
import { createBoundUniform } from '../../packages/shading-viewports/src/programs/boundUniforms';
import { checkBindings, type ActiveVariable } from '../../packages/shading-viewports/src/programs/checkBindings';
import { findVersionLine, programForm } from '../../packages/shading-viewports/src/programs/completeProgram';
import { PROP_TABLE } from '../../packages/shading-viewports/src/props/propTable';

const resolveShaders = (input: unknown, errors: string[]) => PROP_TABLE.shaders.resolve(input, errors);
import { ShaderBindingError } from '../../packages/shading-viewports/src/programs/ShaderBindingError';
import { ShaderCompileError } from '../../packages/shading-viewports/src/programs/ShaderCompileError';
import { describeShaderFailure } from '../../packages/shading-viewports/src/programs/studentShaders';
import { prepareStudentShader } from '../../packages/shading-viewports/src/programs/prepareStudentShader';
import { createShadingUniforms } from '../../packages/shading-viewports/src/store/shadingUniforms';

const GL = {
  float: 0x1406,
  vec2: 0x8b50,
  vec3: 0x8b51,
  vec4: 0x8b52,
  int: 0x1404,
  mat3: 0x8b5b,
  mat4: 0x8b5c,
  sampler2D: 0x8b5e,
} as const;
const v = (name: string, type: keyof typeof GL, size = 1): ActiveVariable => ({ name, type: GL[type], size });

const ES3_VERTEX =
  '#version 300 es\nin vec3 aPosition;\nuniform mat4 uMVP;\nvoid main() { gl_Position = uMVP * vec4(aPosition, 1.0); }\n';
const ES3_FRAGMENT =
  '#version 300 es\nprecision mediump float;\nout vec4 fragColor;\nvoid main() { fragColor = vec4(1.0); }\n';

describe('complete programs and shader bodies', () => {
  it('finds the #version line after blank lines and comments only', () => {
    expect(findVersionLine('#version 300 es\nvoid main() {}')).toEqual({ index: 0, version: '300 es' });
    expect(findVersionLine('\n// a comment\n/* a\n block */\n  #version 100\n')).toEqual({ index: 4, version: '100' });
    expect(findVersionLine('precision mediump float;\n#version 300 es')).toBeNull();
    expect(findVersionLine('void main() {}')).toBeNull();
  });
  it('keeps a complete program as written, with only its #version line blanked (three writes that line)', () => {
    const form = programForm({ vertexShader: ES3_VERTEX, fragmentShader: ES3_FRAGMENT });
    expect(form).toEqual({
      complete: true,
      version: '300 es',
      vertexShader: ES3_VERTEX.replace('#version 300 es', ''),
      fragmentShader: ES3_FRAGMENT.replace('#version 300 es', ''),
    });
    // Same number of lines, so the driver's line n is line n of what the user wrote, after three's own lines.
    if ('vertexShader' in form) expect(form.vertexShader.split('\n').length).toBe(ES3_VERTEX.split('\n').length);
  });
  it('takes GLSL ES 1.00 without a #version line as complete, by its attribute declarations or gl_FragColor', () => {
    const es1 = {
      vertexShader: 'attribute vec3 aPosition;\nvoid main() { gl_Position = vec4(aPosition, 1.0); }',
      fragmentShader: 'precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }',
    };
    expect(programForm(es1)).toMatchObject({ complete: true, version: null, vertexShader: es1.vertexShader });
    expect(programForm({ ...es1, vertexShader: 'void main() {}' })).toMatchObject({ complete: true, version: null });
  });
  it("takes a program in three's names (no #version, in/out) as a shader body, as before", () => {
    expect(
      programForm({
        vertexShader:
          'out vec3 vN;\nvoid main() { vN = normal; gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }',
        fragmentShader: 'in vec3 vN;\nout vec4 fragColor;\nvoid main() { fragColor = vec4(vN, 1.0); }',
      }),
    ).toEqual({ complete: false });
  });
  it('refuses stages of two GLSL versions, and versions WebGL does not have, with a sentence', () => {
    const mixed = prepareStudentShader('phong', {
      vertexShader: ES3_VERTEX,
      fragmentShader: 'precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }',
    });
    expect(mixed).toBeInstanceOf(ShaderCompileError);
    expect((mixed as ShaderCompileError).message).toBe(
      'Phong shading: the vertex shader has #version 300 es but the fragment shader has no #version line (GLSL ES 1.00); both stages must be the same GLSL version.',
    );
    const desktop = prepareStudentShader('flat', {
      vertexShader: '#version 330 core\nvoid main() {}',
      fragmentShader: '#version 330 core\nvoid main() {}',
    });
    expect((desktop as ShaderCompileError).message).toMatch(
      /#version 330 core is not a WebGL version; write #version 300 es \(GLSL ES 3\.00\) or #version 100/,
    );
  });
  it('prepares a complete program without our includes or #line directives, and keeps its bindings', () => {
    const bindings = { uniforms: { uMVP: 'modelViewMatrix' as const } };
    const prepared = prepareStudentShader('gouraud', {
      vertexShader: ES3_VERTEX,
      fragmentShader: ES3_FRAGMENT,
      bindings,
    });
    if (prepared instanceof ShaderCompileError) throw prepared;
    expect(prepared.complete).toEqual({ version: '300 es' });
    expect(prepared.vertexShader).not.toMatch(/#line|#version/);
    expect(prepared.bindings).toBe(bindings);
    const body = prepareStudentShader('gouraud', { vertexShader: 'void main() {}', fragmentShader: 'void main() {}' });
    expect((body as { complete: unknown }).complete).toBeNull();
  });
});

describe('bindings in the shaders prop', () => {
  const pair = { vertexShader: ES3_VERTEX, fragmentShader: ES3_FRAGMENT };
  it('keeps valid bindings and names each bad one, which is left out', () => {
    const errors: string[] = [];
    const shaders = resolveShaders(
      {
        phong: {
          ...pair,
          bindings: {
            attributes: { aPosition: 'position', aColour: [1, 0, 0], aBad: 'colour' },
            uniforms: { uMVP: 'modelViewMatrix', k: 0.5, m: [1, 2, 3, 4, 5], u: 'lightPos' },
            extra: 1,
          },
        },
      },
      errors,
    );
    expect(shaders.phong?.bindings).toEqual({
      attributes: { aPosition: 'position', aColour: [1, 0, 0] },
      uniforms: { uMVP: 'modelViewMatrix', k: 0.5 },
    });
    expect(errors).toEqual([
      'shaders.phong.bindings: unknown key "extra"; only attributes and uniforms are read',
      `shaders.phong.bindings.attributes.aBad is "colour"; use 'position', 'normal', 'uv', or a constant (a number or an array of 1, 2, 3, 4 numbers)`,
      expect.stringMatching(
        /^shaders\.phong\.bindings\.uniforms\.m is \[1,2,3,4,5\]; use 'modelMatrix', 'viewMatrix', .*'pointSize', or a constant \(a number or an array of 1, 2, 3, 4, 9, 16 numbers\)$/,
      ),
      expect.stringMatching(/^shaders\.phong\.bindings\.uniforms\.u is "lightPos"; use 'modelMatrix'/),
    ]);
  });
  it('refuses bindings that are not an object', () => {
    const errors: string[] = [];
    resolveShaders({ flat: { ...pair, bindings: 'aPosition=position' } }, errors);
    expect(errors).toEqual(['shaders.flat.bindings must be { attributes?, uniforms? }, got "aPosition=position"']);
  });
});

describe('checkBindings', () => {
  const mesh = new Set(['position', 'normal']);
  it('passes a CS360A-style program whose names are all bound, and plans aliases, constants and uniform writes', () => {
    const program = {
      attributes: [v('aPosition', 'vec3'), v('aNormal', 'vec3'), v('aColour', 'vec4'), v('gl_VertexID', 'int')],
      uniforms: [
        v('uMMatrix', 'mat4'),
        v('uNormalMatrix', 'mat4'),
        v('objColor', 'vec4'),
        v('lightIntensity', 'float'),
        v('uShininess', 'float'),
        v('viewMatrix', 'mat4'),
      ],
    };
    const bindings = {
      attributes: { aPosition: 'position', aNormal: 'normal', aColour: [1, 1, 1, 1], unused: 'uv' },
      uniforms: {
        uMMatrix: 'modelMatrix',
        uNormalMatrix: 'normalMatrix',
        objColor: 'diffuse',
        lightIntensity: 1,
        notInTheProgram: 'ambient',
      },
    } as const;
    const { problems, plan } = checkBindings(program, bindings, mesh);
    expect(problems).toEqual([]);
    expect(plan.aliases).toEqual({ aPosition: 'position', aNormal: 'normal' });
    expect(plan.attributeConstants).toEqual({ aColour: [1, 1, 1, 1] });
    // viewMatrix (three's) and uShininess (the package's) are written under their own names: not planned.
    expect(plan.uniforms).toEqual([
      { name: 'uMMatrix', type: 'mat4', source: 'modelMatrix' },
      { name: 'uNormalMatrix', type: 'mat4', source: 'normalMatrix' },
      { name: 'objColor', type: 'vec4', source: 'diffuse' },
      { name: 'lightIntensity', type: 'float', source: 1 },
    ]);
  });
  it('names every attribute and uniform left unbound or bound to something of the wrong type', () => {
    const program = {
      attributes: [v('aPosition', 'vec3'), v('aTex', 'vec2'), v('aNormal', 'vec2')],
      uniforms: [
        v('ulightpos', 'vec3'),
        v('uKs', 'vec3'),
        v('uShine', 'vec3'),
        v('uLightPosition', 'vec4'),
        v('lights[0]', 'vec3', 2),
        v('uTex', 'sampler2D'),
        v('normalMatrix', 'mat4'),
        v('k', 'vec3'),
      ],
    };
    const bindings = {
      attributes: { aTex: 'uv', aNormal: 'normal' },
      uniforms: { uKs: 'shininess', uShine: 'shininess', k: [1, 2] },
    } as const;
    const { problems } = checkBindings(program, bindings, mesh);
    // Each problem names the attribute or uniform it is about (the editor marks its declaration from that name).
    expect(problems.map((p) => [p.kind, p.name])).toEqual([
      ['binding', 'aPosition'],
      ['binding', 'aTex'],
      ['binding', 'aNormal'],
      ...['ulightpos', 'uKs', 'uShine', 'uLightPosition', 'lights', 'uTex', 'normalMatrix', 'k'].map((name) => [
        'binding',
        name,
      ]),
    ]);
    expect(problems.map((p) => p.message)).toEqual([
      `attribute vec3 aPosition is not bound: add bindings.attributes.aPosition = 'position', 'normal', 'uv' or a constant`,
      "attribute vec2 aTex is bound to 'uv', but the mesh has no texture coordinates (uv)",
      "attribute vec2 aNormal is bound to 'normal', which it can read as vec3 or vec4, not as vec2",
      expect.stringMatching(
        /^uniform vec3 ulightpos is not bound: add bindings\.uniforms\.ulightpos = 'modelMatrix', .* or a constant \(a number, or an array of numbers\)$/,
      ),
      "uniform vec3 uKs is bound to 'shininess', which is written as float, not as vec3",
      "uniform vec3 uShine is bound to 'shininess', which is written as float, not as vec3",
      'uniform vec4 uLightPosition: the package writes uLightPosition as a vec3; declare it so, or bind it',
      'uniform vec3 lights[2]: uniform arrays and structs cannot be bound; use plain uniforms',
      'uniform sampler2D uTex: the package provides no textures',
      'uniform mat4 normalMatrix: three writes normalMatrix into every program as a mat3; rename your uniform and bind it',
      'uniform vec3 k is bound to a constant of 2 numbers; a vec3 takes 3 numbers',
    ]);
    const error = new ShaderBindingError('phong', problems);
    expect(error.code).toBe('SHADER_BINDING');
    expect(error.stage).toBe('binding');
    expect(error).toBeInstanceOf(ShaderCompileError);
    expect(error.message.split('\n')[0]).toBe(
      "Phong shading: the program's attributes and uniforms do not match its bindings.",
    );
    expect(error.message).toContain('- uniform vec3 uKs is bound to');
  });
});

describe('bound uniform values', () => {
  // The component's scene: camera at (0, 0, 3) looking at the origin; an object turned and stretched.
  const camera = new PerspectiveCamera(45, 1.5, 0.1, 100);
  camera.position.set(0, 0, 3);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  const object = new Object3D();
  object.quaternion.copy(new Quaternion(0.2, 0.3, 0.1, 0.93).normalize());
  object.scale.set(1.6, 0.6, 1);
  object.updateMatrixWorld();
  const uniforms = createShadingUniforms();
  (uniforms.uLightPosition!.value as Vector3).set(3, 4, 5);
  (uniforms.uDiffuse!.value as Vector3).set(0.1, 0.2, 0.3);
  uniforms.uShininess!.value = 51.2;
  const context = { object, camera, uniforms, normalMatrix: 'inverse-transpose' as const };
  const value = (name: string, type: string, source: Parameters<typeof createBoundUniform>[0]['source']) => {
    const bound = createBoundUniform({ name, type, source });
    bound.write(context);
    return bound.uniform.value as unknown;
  };

  it('writes the light in world space, or in eye space (the camera sits at z = 3), as a vec3 or with w = 1', () => {
    expect((value('p', 'vec3', 'lightPosition') as Vector3).toArray()).toEqual([3, 4, 5]);
    expect((value('p', 'vec4', 'lightPositionEye') as Vector4).toArray().map((x) => +x.toFixed(12))).toEqual([
      3, 4, 2, 1,
    ]);
    expect((value('c', 'vec4', 'diffuse') as Vector4).toArray()).toEqual([0.1, 0.2, 0.3, 1]);
    expect(value('s', 'float', 'shininess')).toBe(51.2);
    expect((value('e', 'vec3', 'cameraPosition') as Vector3).toArray().map((x) => +x.toFixed(12))).toEqual([0, 0, 3]);
  });
  it("writes the normal matrix as three's getNormalMatrix gives it, as a mat3 or in the upper 3x3 of a mat4", () => {
    const modelView = new Matrix4().multiplyMatrices(camera.matrixWorldInverse, object.matrixWorld);
    const expected = new Matrix3().getNormalMatrix(modelView).elements;
    const m3 = (value('n', 'mat3', 'normalMatrix') as Matrix3).elements;
    m3.forEach((x, i) => expect(x).toBeCloseTo(expected[i]!, 12));
    const m4 = (value('n', 'mat4', 'normalMatrix') as Matrix4).elements;
    const upper = [m4[0], m4[1], m4[2], m4[4], m4[5], m4[6], m4[8], m4[9], m4[10]];
    upper.forEach((x, i) => expect(x).toBeCloseTo(expected[i]!, 12));
    expect([m4[3], m4[7], m4[11], m4[12], m4[13], m4[14], m4[15]]).toEqual([0, 0, 0, 0, 0, 0, 1]);
    // The naive choice of the normal-matrix lesson: the model-view's own upper 3x3.
    const naive = createBoundUniform({ name: 'n', type: 'mat3', source: 'normalMatrix' });
    naive.write({ ...context, normalMatrix: 'model-view' });
    (naive.uniform.value as Matrix3).elements.forEach((x, i) =>
      expect(x).toBeCloseTo(new Matrix3().setFromMatrix4(modelView).elements[i]!, 12),
    );
  });
  it('writes the matrices of the draw, and constants as given', () => {
    expect((value('m', 'mat4', 'modelViewMatrix') as Matrix4).elements).toEqual(
      new Matrix4().multiplyMatrices(camera.matrixWorldInverse, object.matrixWorld).elements,
    );
    expect((value('m', 'mat4', 'projectionMatrix') as Matrix4).elements).toEqual(camera.projectionMatrix.elements);
    expect(value('k', 'float', 0.8)).toBe(0.8);
    expect(value('b', 'bool', 1)).toBe(true);
    expect(Array.from(value('c', 'vec3', [0.5, 0.25, 1]) as Float32Array)).toEqual([0.5, 0.25, 1]);
    expect(value('i', 'ivec2', [1, 2])).toBeInstanceOf(Int32Array);
  });
});

describe('errors of complete programs', () => {
  it("renumbers the driver's lines by the lines three put in front, and explains ES 1.00's missing derivatives", () => {
    const fragment =
      '#extension GL_OES_standard_derivatives : enable\nprecision highp float;\nvarying vec3 p;\nvoid main() {\n  vec3 n = dFdx(p);\n  gl_FragColor = vec4(n, 1.0);\n}';
    const log =
      "WARNING: 0:3: 'GL_OES_standard_derivatives' : extension is not supported\nERROR: 0:7: 'dFdx' : no matching overloaded function found\n";
    const message = describeShaderFailure(
      'flat',
      'fragment',
      log,
      { vertexShader: '', fragmentShader: fragment },
      { lineOffset: 2, version: null },
    );
    expect(message).toContain("WARNING: 0:1: 'GL_OES_standard_derivatives'");
    expect(message).toContain("ERROR: 0:5: 'dFdx'");
    expect(message).toContain(
      'fragmentShader, line 5:\n  4 | void main() {\n> 5 |   vec3 n = dFdx(p);\n  6 |   gl_FragColor = vec4(n, 1.0);',
    );
    expect(message).toContain('This program is GLSL ES 1.00, to which WebGL2 offers no derivatives');
    expect(message).toContain('(In "ERROR: 0:n", n is the line of your fragmentShader.)');
  });
});
