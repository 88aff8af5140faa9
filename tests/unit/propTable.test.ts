// Proves the prop table is one definition that every view of it agrees with: seeded random prop values written as
// attributes read back as the same values; the element's attribute names are the ones documented; the store starts
// at the table's defaults; each panel input writes what it reads. It renders nothing (the panel in a browser is
// tested by tests/visual/interaction.spec.ts and fidelity.spec.ts).
import { describe, expect, it } from 'vitest';
import { MATERIAL_PRESET_NAMES, MATERIAL_PRESETS } from '../../packages/shading-viewports/src/core/materialPresets';
import { SHADING_MODELS } from '../../packages/shading-viewports/src/models/shadingModels';
import { toHex } from '../../packages/shading-viewports/src/core/parseColor';
import {
  ATTRIBUTE_NAMES,
  attributesToProps,
  propsToAttributes,
} from '../../packages/shading-viewports/src/props/attributes';
import {
  PROP_NAMES,
  PROP_TABLE,
  STORE_PROP_NAMES,
  sameValue,
  type ResolvedProps,
} from '../../packages/shading-viewports/src/props/propTable';
import { resolveProps } from '../../packages/shading-viewports/src/props/resolveProps';
import { createShadingStore } from '../../packages/shading-viewports/src/store/createShadingStore';
import { seededRandom } from '../oracles/seededRandom';

/** Random props as a user might pass them: each prop set or not, hex colours, presets or custom materials. */
function randomProps(random: () => number): Record<string, unknown> {
  const pick = <T>(items: readonly T[]): T => items[Math.floor(random() * items.length)] as T;
  const maybe = (p = 0.5) => random() < p;
  const number = (lo: number, hi: number) => Math.round((lo + random() * (hi - lo)) * 1000) / 1000;
  const hex = () =>
    `#${Math.floor(random() * 0xffffff)
      .toString(16)
      .padStart(6, '0')}`;
  const quaternion = () => {
    const q = [number(-1, 1), number(-1, 1), number(-1, 1), number(-1, 1)];
    return q.every((x) => x === 0) ? [0, 0, 0, 1] : q;
  };
  const props: Record<string, unknown> = {};
  if (maybe()) props.mesh = pick(['teapot', 'sphere', 'meshes/bunny.obj', 'https://example.org/a b.json']);
  if (maybe()) props.models = SHADING_MODELS.filter(() => maybe(0.7)).concat(['phong']);
  if (maybe())
    props.light = { position: [number(-20, 20), number(-20, 20), number(-20, 20)], ...(maybe() && { color: hex() }) };
  if (maybe()) props.zoom = number(0.25, 4);
  if (maybe())
    props.material = maybe()
      ? pick(MATERIAL_PRESET_NAMES)
      : { ambient: hex(), diffuse: hex(), specular: hex(), shininess: number(1, 200) };
  if (maybe()) props.linked = maybe();
  if (maybe()) props.mode = pick(['triangles', 'lines', 'points']);
  if (maybe()) props.pointSize = number(1, 16);
  if (maybe()) props.scale = [number(0.1, 3), number(0.1, 3), number(0.1, 3)];
  if (maybe()) props.normalMatrix = pick(['inverse-transpose', 'model-view']);
  if (maybe()) props.debug = { [pick(SHADING_MODELS)]: { normals: maybe(), wireframe: maybe(), light: maybe() } };
  if (maybe())
    props.rotation = maybe()
      ? quaternion()
      : { [pick(SHADING_MODELS)]: quaternion(), [pick(SHADING_MODELS)]: quaternion() };
  if (maybe()) props.background = hex();
  if (maybe()) props.controls = maybe();
  if (maybe()) props.antialias = maybe();
  if (maybe()) props.pixelRatio = pick([0.5, 1, 1.5, 3]);
  if (maybe()) props.creaseAngle = number(0, 180);
  if (maybe()) props.maxTriangles = Math.floor(random() * 1e6);
  if (maybe()) props.format = pick(['obj', 'ply', 'course-json']);
  if (maybe()) props.recomputeNormals = true;
  if (maybe()) props.dracoPath = pick(['/draco/', 'https://cdn.example.org/draco/']);
  if (maybe()) props.label = pick(['Figure 3: the teapot', 'Phong "highlights" & <b>bold</b>']);
  if (maybe()) props.description = pick(['The highlight moves with the light.', 'é, ü — and 100%']);
  return props;
}

/** Quaternions come back normalised from text with a few digits: equal to 1e-9. */
function closeRotation(a: ResolvedProps['rotation'], b: ResolvedProps['rotation']): boolean {
  return SHADING_MODELS.every((model) => a[model]!.every((x, i) => Math.abs(x - (b[model]![i] as number)) < 1e-9));
}

describe('prop table', () => {
  it('writes any resolved props as attributes that read back as the same props (500 seeded cases)', () => {
    const random = seededRandom(10);
    for (let n = 0; n < 500; n++) {
      const { resolved, errors } = resolveProps(randomProps(random));
      expect(errors, `case ${n}`).toEqual([]);
      const attributes = new Map(propsToAttributes(resolved));
      const { props, problems } = attributesToProps((name) => attributes.get(name));
      expect(problems, `case ${n}`).toEqual([]);
      const again = resolveProps(props);
      expect(again.errors, `case ${n}`).toEqual([]);
      for (const name of PROP_NAMES) {
        if (name === 'shaders') continue; // JavaScript only: no attribute.
        const same =
          name === 'rotation'
            ? closeRotation(resolved.rotation, again.resolved.rotation)
            : sameValue(name, resolved[name], again.resolved[name]);
        expect(
          same,
          `case ${n}, ${name}: ${JSON.stringify(resolved[name])} came back as ${JSON.stringify(again.resolved[name])} via ${JSON.stringify([...attributes])}`,
        ).toBe(true);
      }
    }
  });

  it('writes a preset changed in the panel as the preset and what changed, so its colours read back exactly', () => {
    const { resolved } = resolveProps({ material: 'jade' });
    const changed = { ...resolved, material: { ...resolved.material, shininess: 30, name: 'custom' as const } };
    expect(propsToAttributes({ material: changed.material })).toEqual([
      ['material', 'jade'],
      ['shininess', '30'],
    ]);
    const attributes = new Map(propsToAttributes({ material: changed.material }));
    const back = resolveProps(attributesToProps((name) => attributes.get(name)).props).resolved.material;
    expect(back).toEqual({ ...MATERIAL_PRESETS.jade, shininess: 30, name: 'custom' });
  });

  it('writes nothing for the defaults', () => {
    expect(propsToAttributes(resolveProps({}).resolved)).toEqual([]);
  });

  it('reads the attributes the element has always documented, and the new ones', () => {
    const documented = [
      'mesh',
      'models',
      'light',
      'light-color',
      'material',
      'ambient',
      'diffuse',
      'specular',
      'shininess',
      'zoom',
      'linked',
      'controls',
    ];
    const more = [
      'background',
      'mode',
      'point-size',
      'scale',
      'normal-matrix',
      'format',
      'crease-angle',
      'recompute-normals',
      'max-triangles',
      'antialias',
      'debug',
      'rotation',
      'draco-path',
      'pixel-ratio',
      'uniforms',
      'label',
      'description',
    ];
    expect([...ATTRIBUTE_NAMES].sort()).toEqual([...documented, ...more].sort());
  });

  it('reads attributes as a page author writes them', () => {
    const attributes: Record<string, string> = {
      light: ' 1, 2 3 ',
      'light-color': '#ff0000',
      material: 'bronze',
      shininess: '10',
      controls: 'false',
      linked: '',
      debug: 'phong:normals,wireframe flat:light',
      rotation: 'phong:0,1,0,1',
    };
    const { props, problems } = attributesToProps((name) => attributes[name]);
    expect(problems).toEqual([]);
    const { resolved, errors } = resolveProps(props);
    expect(errors).toEqual([]);
    expect(resolved.light).toEqual({ position: [1, 2, 3], color: [1, 0, 0] });
    expect(resolved.material).toEqual({ ...MATERIAL_PRESETS.bronze, shininess: 10, name: 'custom' });
    expect(resolved.controls).toBe(false);
    expect(resolved.linked).toBe(true);
    expect(resolved.debug.phong).toEqual({ normals: true, wireframe: true, light: false });
    expect(resolved.debug.flat).toEqual({ normals: false, wireframe: false, light: true });
    expect(resolved.rotation.phong.map((x) => Math.round(x * 1e6) / 1e6)).toEqual([0, 0.707107, 0, 0.707107]);
    expect(resolved.rotation.flat).toEqual([0, 0, 0, 1]);
  });

  it('names each attribute it cannot read and keeps the default', () => {
    const attributes: Record<string, string> = {
      zoom: 'big',
      light: '1,2',
      ambient: 'greenish',
      rotation: '1,2',
      debug: 'phong',
    };
    const { props, problems } = attributesToProps((name) => attributes[name]);
    expect(problems).toEqual([
      'light="1,2" must be three numbers such as "3,4,5"',
      'zoom="big" is not a number',
      'ambient="greenish" is not a CSS colour such as "#805533"',
      'debug="phong": "phong" must be a model and its views, such as "phong:normals,wireframe"',
      'rotation="1,2" must be four numbers such as "0,0.38,0,0.92"',
    ]);
    expect(props.zoom).toBeUndefined();
    expect(props.light).toBeUndefined();
  });

  it('refuses bad rotations with a sentence', () => {
    const { resolved, errors } = resolveProps({ rotation: { phong: [0, 0, 0, 0], toon: [0, 0, 0, 1] } });
    expect(errors).toEqual([
      'rotation.phong must be a quaternion [x, y, z, w] of four finite numbers, not all zero, got [0,0,0,0]',
      `rotation: unknown shading model "toon"; use 'flat', 'gouraud', 'phong', 'blinn-phong'`,
    ]);
    expect(resolved.rotation.phong).toEqual([0, 0, 0, 1]);
  });

  it('starts the store at the table defaults', () => {
    const state = createShadingStore().getState();
    for (const name of STORE_PROP_NAMES)
      expect(sameValue(name, state[name], PROP_TABLE[name].default), name).toBe(true);
  });

  it('starts each viewport at its model’s rotation, and a double-click goes back there', () => {
    const store = createShadingStore();
    const { resolved } = resolveProps({ models: ['phong', 'flat'], rotation: { phong: [0, 1, 0, 1] } });
    store.change({ models: resolved.models, rotation: resolved.rotation });
    const [phong, flat] = store.getState().rotations;
    expect(phong?.y).toBeCloseTo(Math.SQRT1_2, 12);
    expect(flat?.w).toBe(1);
    store.rotate(0, flat!.clone().set(1, 0, 0, 0));
    expect(store.getState().rotations[0]?.x).not.toBeCloseTo(0, 3);
    store.resetRotation(0);
    expect(store.getState().rotations[0]?.y).toBeCloseTo(Math.SQRT1_2, 12);
  });

  it('has panel inputs that show what they write', () => {
    const { resolved } = resolveProps({ material: 'jade', light: { position: [1, 2, 3] }, scale: [1, 2, 0.5] });
    for (const name of STORE_PROP_NAMES) {
      for (const input of PROP_TABLE[name].panel ?? []) {
        const value = resolved[name] as never;
        // Writing what an input shows changes nothing (or gives back the same value).
        const same = input.write(value, input.read(value));
        expect(same === undefined || sameValue(name, same, value), `${name}.${input.key}`).toBe(true);
      }
    }
    const inputs = PROP_TABLE.material.panel ?? [];
    const select = inputs.find((input) => input.key === 'material');
    const diffuse = inputs.find((input) => input.key === 'diffuse');
    const ruby = select?.write(resolved.material, 'ruby');
    expect(ruby).toEqual({ ...MATERIAL_PRESETS.ruby, name: 'ruby' });
    const red = diffuse?.write(ruby!, '#ff0000');
    expect(red?.name).toBe('custom');
    expect(toHex(red!.diffuse)).toBe('#ff0000');
    expect(red?.specular).toEqual(MATERIAL_PRESETS.ruby.specular);
    const lightY = (PROP_TABLE.light.panel ?? []).find((input) => input.key === 'lightY');
    expect(lightY?.write(resolved.light, 7)?.position).toEqual([1, 7, 3]);
    const scaleZ = (PROP_TABLE.scale.panel ?? []).find((input) => input.key === 'scaleZ');
    expect(scaleZ?.write(resolved.scale, 0)).toBeUndefined();
  });
});

describe('README', () => {
  it('lists every prop of the table in its props table, and no prop the table does not have', async () => {
    const { readFileSync } = await import('node:fs');
    const readme = readFileSync(new URL('../../README.md', import.meta.url), 'utf8');
    const table = readme.slice(readme.indexOf('## Props'), readme.indexOf('\n## ', readme.indexOf('## Props') + 5));
    const listed = [...table.matchAll(/^\| `(\w+)`/gm)].map((m) => m[1]);
    const callbacks = ['ref', 'onReady', 'onError', 'className'];
    expect([...listed].sort()).toEqual([...PROP_NAMES, ...callbacks].sort());
  });
});
