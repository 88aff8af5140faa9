// Proves the lab's binding proposals: for the real submissions of tests/fixtures/submissions (their active names
// written here from reading their GLSL, since Node has no WebGL), the guesses are the bindings they ship where the
// names are obvious; current bindings are kept and checked; three's and the package's own names need none; every
// problem has its sentence; and a row has a problem exactly when the component's own check (checkBindings) would
// refuse it. It does not compile GLSL (tests/visual/labActiveNames.spec.ts runs activeNames in Chromium).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import type {
  ActiveName,
  ActiveNames,
  BindingRow,
} from '../../../packages/shading-viewports/src/lab/bindings/BindingRow';
import { explainBinding } from '../../../packages/shading-viewports/src/lab/bindings/explainBinding';
import { guessSource } from '../../../packages/shading-viewports/src/lab/bindings/guessSource';
import {
  mergeActiveNames,
  proposeBindings,
} from '../../../packages/shading-viewports/src/lab/bindings/proposeBindings';
import { checkBindings, GLSL_TYPES } from '../../../packages/shading-viewports/src/programs/checkBindings';
import type { ShaderBindings } from '../../../packages/shading-viewports/src/props/bindingVocabulary';

const SUBMISSIONS = 'tests/fixtures/submissions';
const readJson = (path: string) => JSON.parse(readFileSync(join(SUBMISSIONS, path), 'utf8')) as Record<string, unknown>;
const COURSE = readJson('grading.config.json').bindings as Required<ShaderBindings>;
/** A submission's bindings as the grading CLI reads them: the course config's, with the folder's bindings.json over them. */
const shipped = (folder: string): Required<ShaderBindings> => {
  let own: ShaderBindings = {};
  try {
    own = readJson(`${folder}/bindings.json`) as ShaderBindings;
  } catch {
    // No bindings.json: the course's names.
  }
  return { attributes: { ...COURSE.attributes, ...own.attributes }, uniforms: { ...COURSE.uniforms, ...own.uniforms } };
};

const v = (type: string, ...names: string[]): ActiveName[] => names.map((name) => ({ name, type }));

// The active names of each model's program, from reading the files (every declared name is used in them).
const PROGRAMS: Record<string, ActiveNames[]> = {
  'own-es300': [
    {
      attributes: v('vec3', 'aPosition'),
      uniforms: [
        ...v('mat4', 'uMMatrix', 'uVMatrix', 'uPMatrix'),
        ...v('vec3', 'uLightPos', 'uLightColor', 'uKa', 'uKd', 'uKs'),
        ...v('float', 'uShininess'),
      ],
    },
    {
      attributes: v('vec3', 'aPosition', 'aNormal'),
      uniforms: [
        ...v('mat4', 'uMMatrix', 'uVMatrix', 'uPMatrix', 'uNormalMatrix'),
        ...v('vec3', 'uLightPos', 'uLightColor', 'uKa', 'uKd', 'uKs'),
        ...v('float', 'uShininess'),
      ],
    },
  ],
  'cs360-m0nil': [
    {
      attributes: v('vec3', 'aPosition'),
      uniforms: [
        ...v('mat4', 'uMMatrix', 'uPMatrix', 'uVMatrix'),
        ...v('vec4', 'objColor'),
        ...v('vec3', 'ulightpos', 'uAmbientColor'),
      ],
    },
    {
      attributes: v('vec3', 'aPosition', 'aNormal'),
      uniforms: [
        ...v('mat4', 'uMMatrix', 'uPMatrix', 'uVMatrix'),
        ...v('vec3', 'ulightpos', 'uAmbientColor'),
        ...v('vec4', 'objColor'),
      ],
    },
  ],
  'own-es100': [
    {
      attributes: v('vec3', 'aVertexPosition'),
      uniforms: [
        ...v('mat4', 'uMVMatrix', 'uPMatrix'),
        ...v('vec4', 'uLightPosEye'),
        ...v('vec3', 'uLightColor', 'uAmbient', 'uDiffuse', 'uSpecular'),
        ...v('float', 'uShininess'),
      ],
    },
    {
      attributes: v('vec3', 'aVertexPosition', 'aVertexNormal'),
      uniforms: [
        ...v('mat4', 'uMVMatrix', 'uPMatrix'),
        ...v('mat3', 'uNMatrix'),
        ...v('vec4', 'uLightPosEye'),
        ...v('vec3', 'uLightColor', 'uAmbient', 'uDiffuse', 'uSpecular'),
        ...v('float', 'uShininess'),
      ],
    },
  ],
  'ntu-icg-s3131212': [
    {
      attributes: v('vec3', 'aVertexPosition', 'aFrontColor', 'aVertexNormal'),
      uniforms: [
        ...v('vec3', 'lightColor1', 'lightColor2', 'lightColor3'),
        ...v('vec4', 'lightPosition1', 'lightPosition2', 'lightPosition3'),
        ...v('float', 'Ka', 'Kd', 'Ks', 'Shininess'),
        ...v('mat4', 'uMVMatrix', 'uPMatrix'),
      ],
    },
  ],
};

const rowOf = (rows: BindingRow[], name: string) => rows.find((r) => r.name === name)!;
/** The value each active name reads, whoever provides it. */
const sources = (rows: BindingRow[]) =>
  Object.fromEntries(rows.filter((r) => r.type !== null).map((r) => [r.name, r.source]));
/** What a submission's shipped bindings give the same names: its binding, or the name itself (three's and the package's own). */
const shippedSources = (folder: string, active: ActiveNames) => {
  const bindings = shipped(folder);
  const own = (name: string) =>
    name.startsWith('u') && /^u[A-Z]/.test(name) ? name.charAt(1).toLowerCase() + name.slice(2) : name;
  return Object.fromEntries([
    ...active.attributes.map((a) => [a.name, bindings.attributes[a.name] ?? a.name]),
    ...active.uniforms.map((u) => [u.name, bindings.uniforms[u.name] ?? own(u.name)]),
  ]);
};

describe('proposeBindings on the real submissions', () => {
  it.each(['own-es300', 'cs360-m0nil', 'own-es100'])('%s: every guess is the binding it ships', (folder) => {
    const active = mergeActiveNames(...PROGRAMS[folder]!);
    const { rows, bindings } = proposeBindings(active);
    expect(
      rows.filter((r) => r.problem !== null),
      folder,
    ).toEqual([]);
    expect(sources(rows)).toEqual(shippedSources(folder, active));
    // What the proposal adds to the table are exactly the guesses; three's and the package's own names need none.
    for (const r of rows) {
      expect(r.guessed, r.name).toBe(r.by === 'binding');
      if (r.by === 'binding')
        expect((bindings.uniforms ?? {})[r.name] ?? (bindings.attributes ?? {})[r.name], r.name).toBe(r.source);
      else expect((bindings.uniforms ?? {})[r.name], r.name).toBeUndefined();
    }
  });

  it('own-es300: the course config’s bindings, name for name, with uLightColor and uShininess the package’s own', () => {
    const { rows, bindings } = proposeBindings(mergeActiveNames(...PROGRAMS['own-es300']!));
    expect(bindings.attributes).toEqual(COURSE.attributes);
    const { uLightColor, uShininess, ...bound } = COURSE.uniforms;
    expect(bindings.uniforms).toEqual(bound);
    expect([uLightColor, uShininess]).toEqual(['lightColor', 'shininess']);
    expect(rowOf(rows, 'uLightColor')).toMatchObject({ by: 'package', source: 'lightColor', guessed: false });
    expect(rowOf(rows, 'uNormalMatrix')).toMatchObject({ type: 'mat4', source: 'normalMatrix', guessed: true });
  });

  it('ntu-icg-s3131212: the obvious names guessed, three lights and scalar coefficients left to the student, with reasons', () => {
    const active = mergeActiveNames(...PROGRAMS['ntu-icg-s3131212']!);
    const { rows } = proposeBindings(active);
    const ships = shipped('ntu-icg-s3131212');
    for (const name of ['uMVMatrix', 'uPMatrix', 'Shininess'])
      expect(rowOf(rows, name).source, name).toBe(ships.uniforms[name]);
    for (const name of ['aVertexPosition', 'aVertexNormal'])
      expect(rowOf(rows, name).source, name).toBe(ships.attributes[name]);
    // Numbered lights are not obvious (three of them cannot all be the one light), nor is a per-vertex colour.
    for (const name of ['lightPosition1', 'lightColor2', 'aFrontColor'])
      expect(rowOf(rows, name)).toMatchObject({ source: null, problem: 'unbound' });
    // Ka is the ambient coefficient, but as a float: it cannot read the package's vec3.
    expect(rowOf(rows, 'Ka')).toMatchObject({ source: null, problem: 'type-guess', suggestion: 'ambient' });
    expect(explainBinding(rowOf(rows, 'Ka'))).toBe(
      "Ka is a float, but 'ambient' is written as vec3 or vec4: declare Ka as vec3 to read it, or bind it to 'shininess', 'pointSize' or a constant (one number)",
    );
    // With the bindings it ships, every row is bound and none has a problem.
    const withShipped = proposeBindings(active, ships);
    expect(withShipped.rows.filter((r) => r.type !== null && r.problem !== null)).toEqual([]);
    expect(withShipped.rows.filter((r) => r.guessed)).toEqual([]);
  });
});

describe('proposeBindings with current bindings', () => {
  const active: ActiveNames = {
    attributes: [...v('vec3', 'aPosition', 'position'), ...v('vec2', 'aNormal')],
    uniforms: [
      ...v('mat4', 'uMMatrix', 'modelMatrix', 'uNormalMatrix'),
      ...v('vec3', 'uKa', 'uKd', 'uLightPosition'),
      ...v('float', 'uShininess', 'uKs'),
      ...v('mat4', 'normalMatrix'),
      ...v('sampler2D', 'uTexture'),
      { name: 'uLights', type: 'vec3', size: 3 },
      ...v('vec3', 'uLight.position'),
      ...v('mat4', 'uMVP'),
    ],
  };
  const current: ShaderBindings = {
    attributes: { aPosition: 'normal', gone: 'position' },
    uniforms: {
      uKa: 'ambiant',
      uShininess: 'ambient',
      uNormalMatrix: [1, 2],
      uKd: [0.5, 0.5, 0.5],
      modelMatrix: 'viewMatrix',
      uFoo: 'diffuse',
    },
  };
  const { rows, bindings } = proposeBindings(active, current);

  it('keeps each current binding, checked, and guesses only the rest', () => {
    expect(rowOf(rows, 'aPosition')).toMatchObject({ source: 'normal', by: 'binding', guessed: false, problem: null });
    expect(rowOf(rows, 'uKa')).toMatchObject({ source: 'ambiant', guessed: false, problem: 'unknown-source' });
    expect(rowOf(rows, 'uShininess')).toMatchObject({ source: 'ambient', problem: 'type' });
    expect(rowOf(rows, 'uNormalMatrix')).toMatchObject({ source: [1, 2], problem: 'constant' });
    expect(rowOf(rows, 'uKd')).toMatchObject({ source: [0.5, 0.5, 0.5], problem: null });
    expect(rowOf(rows, 'uMMatrix')).toMatchObject({ source: 'modelMatrix', guessed: true, problem: null });
    expect(rowOf(rows, 'uKs')).toMatchObject({ source: null, problem: 'type-guess', suggestion: 'specular' });
    expect(rowOf(rows, 'aNormal')).toMatchObject({ source: null, problem: 'type-guess', suggestion: 'normal' });
    expect(rowOf(rows, 'uMVP')).toMatchObject({ source: null, problem: 'unbound' });
    // Bindings of names the program does not have are kept (another model's program may use them) and flagged.
    expect(rowOf(rows, 'uFoo')).toMatchObject({
      kind: 'uniform',
      type: null,
      source: 'diffuse',
      problem: 'not-in-program',
    });
    expect(rowOf(rows, 'gone')).toMatchObject({ kind: 'attribute', type: null, problem: 'not-in-program' });
    expect(bindings).toEqual({
      attributes: current.attributes,
      uniforms: { ...current.uniforms, uMMatrix: 'modelMatrix' },
    });
  });

  it('marks three’s and the package’s own names, and what cannot be bound', () => {
    expect(rowOf(rows, 'position')).toMatchObject({
      kind: 'attribute',
      source: 'position',
      by: 'three',
      problem: null,
    });
    expect(rowOf(rows, 'modelMatrix')).toMatchObject({ source: 'modelMatrix', by: 'three', problem: 'three-owns' });
    expect(rowOf(rows, 'normalMatrix')).toMatchObject({ by: 'three', problem: 'three-type' });
    expect(rowOf(rows, 'uLightPosition')).toMatchObject({ source: 'lightPosition', by: 'package', problem: null });
    for (const name of ['uTexture', 'uLights', 'uLight.position'])
      expect(rowOf(rows, name).problem, name).toBe('not-bindable');
  });

  it('explains every problem in a sentence, in the program’s own names', () => {
    expect(explainBinding(rowOf(rows, 'uShininess'))).toBe(
      "uShininess is a float, but 'ambient' is written as vec3 or vec4: bind uShininess to 'shininess', 'pointSize' or a constant (one number), or declare it as vec3",
    );
    const unknown = explainBinding(rowOf(rows, 'uKa'))!;
    expect(unknown).toMatch(
      /^uKa is bound to 'ambiant', which the package does not provide: a vec3 uniform can be bound to /,
    );
    // The valid ones for a vec3, and only those.
    for (const source of [
      'cameraPosition',
      'lightPosition',
      'lightPositionEye',
      'lightColor',
      'ambient',
      'diffuse',
      'specular',
    ])
      expect(unknown).toContain(`'${source}'`);
    expect(unknown).not.toContain("'shininess'");
    expect(explainBinding(rowOf(rows, 'uNormalMatrix'))).toBe(
      'uNormalMatrix is a mat4, which takes 16 numbers, but is bound to a constant of 2',
    );
    expect(explainBinding(rowOf(rows, 'uFoo'))).toMatch(
      /^uFoo is bound to 'diffuse', but the program has no active uniform uFoo/,
    );
    expect(explainBinding(rowOf(rows, 'modelMatrix'))).toMatch(/three writes it into every program itself/);
    expect(explainBinding(rowOf(rows, 'normalMatrix'))).toBe(
      'three writes normalMatrix into every program as a mat3, but the program declares it as a mat4: declare it so, or rename it and bind it',
    );
    expect(explainBinding(rowOf(rows, 'uMVP'))).toBe(
      "uniform mat4 uMVP is not bound, and its name says nothing the package provides: bind it to 'modelMatrix', 'viewMatrix', 'projectionMatrix', 'modelViewMatrix', 'normalMatrix' or a constant (16 numbers)",
    );
    expect(explainBinding(rowOf(rows, 'uTexture'))).toMatch(/provides no textures/);
    expect(explainBinding(rowOf(rows, 'uLights'))).toMatch(/^uLights\[3\] is a uniform array/);
    for (const r of rows) expect(explainBinding(r) === null, r.name).toBe(r.problem === null);
  });

  it('has a problem exactly where the component’s checkBindings refuses the name', () => {
    const enumOf = Object.fromEntries(Object.entries(GLSL_TYPES).map(([code, name]) => [name, Number(code)]));
    const all = [
      rows,
      ...Object.entries(PROGRAMS).map(
        ([folder, programs]) =>
          proposeBindings(mergeActiveNames(...programs), folder === 'ntu-icg-s3131212' ? undefined : shipped(folder))
            .rows,
      ),
    ];
    let compared = 0;
    for (const list of all) {
      for (const r of list) {
        if (r.type === null) continue; // checkBindings ignores bindings of names the program does not have
        const variable = { name: r.size > 1 ? `${r.name}[0]` : r.name, type: enumOf[r.type]!, size: r.size };
        const program =
          r.kind === 'attribute' ? { attributes: [variable], uniforms: [] } : { attributes: [], uniforms: [variable] };
        const bindings = {
          [r.kind === 'attribute' ? 'attributes' : 'uniforms']:
            r.by === 'binding' && r.source !== null
              ? { [r.name]: r.source }
              : r.problem === 'three-owns'
                ? { [r.name]: 'viewMatrix' }
                : {},
        };
        const { problems } = checkBindings(program, bindings, new Set(['position', 'normal', 'uv']));
        expect(problems.length > 0, `${r.name}: ${problems.map((p) => p.message).join('; ')}`).toBe(r.problem !== null);
        compared++;
      }
    }
    expect(compared).toBeGreaterThan(60);
  });
});

describe('guessSource', () => {
  it.each([
    ['attribute', 'aVertexPosition', 'position'],
    ['attribute', 'a_position', 'position'],
    ['attribute', 'inPosition', 'position'],
    ['attribute', 'aNormal', 'normal'],
    ['attribute', 'aTexCoord', 'uv'],
    ['attribute', 'uv', 'uv'],
    ['uniform', 'u_model', 'modelMatrix'],
    ['uniform', 'uWorldMatrix', 'modelMatrix'],
    ['uniform', 'uModelViewMatrix', 'modelViewMatrix'],
    ['uniform', 'uMVMatrix', 'modelViewMatrix'],
    ['uniform', 'uProjection', 'projectionMatrix'],
    ['uniform', 'uNMatrix', 'normalMatrix'],
    ['uniform', 'u_lightPosition', 'lightPosition'],
    ['uniform', 'ulightpos', 'lightPosition'],
    ['uniform', 'uLightPosEye', 'lightPositionEye'],
    ['uniform', 'eyeLightPos', 'lightPositionEye'],
    ['uniform', 'lightColor', 'lightColor'],
    ['uniform', 'ambient', 'ambient'],
    ['uniform', 'uAmbientColor', 'ambient'],
    ['uniform', 'objColor', 'diffuse'],
    ['uniform', 'uNs', 'shininess'],
    ['uniform', 'uSpecularExponent', 'shininess'],
    ['uniform', 'uMVP', null],
    ['uniform', 'lightPosition1', null],
    ['uniform', 'uTime', null],
    ['uniform', 'aspect', null],
    ['attribute', 'aFrontColor', null],
  ] as const)('%s %s → %s', (kind, name, expected) => {
    expect(guessSource(kind, name)).toBe(expected);
  });
});
