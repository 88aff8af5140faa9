// Proves the viewports' accessible names say what the picture shows: the issue's example sentence word for word, and
// for every prop that changes the picture (the table's scene parts, read from the table, plus mode and debug) a name
// that changes with it. It does not check the names in a browser (tests/visual/figureAccess.spec.ts does).
import { describe, expect, it } from 'vitest';
import { SCENE_PROP_NAMES } from '../../packages/shading-viewports/src/props/sceneProps';
import { resolveProps } from '../../packages/shading-viewports/src/props/resolveProps';
import { createShadingStore } from '../../packages/shading-viewports/src/store/createShadingStore';
import { describeTurn, describeView, type ViewFacts } from '../../packages/shading-viewports/src/viewport/describeView';
import { describeFigure, VIEW_KEYS_SENTENCE } from '../../packages/shading-viewports/src/viewport/figureName';
import { meshName } from '../../packages/shading-viewports/src/viewport/meshName';
import { viewFactsOf } from '../../packages/shading-viewports/src/viewport/useViewName';

const half = (degrees: number) => (degrees * Math.PI) / 360;

/** The facts of a figure with these props, as the store holds them, for the viewport in `slot`. */
function factsWith(props: Record<string, unknown>, slot = 2): ViewFacts {
  const store = createShadingStore();
  const { resolved, errors } = resolveProps(props);
  expect(errors).toEqual([]);
  const { models, light, material, mode, debug, rotation, zoom, scale, normalMatrix, background } = resolved;
  store.change({ models, light, material, mode, debug, rotation, zoom, scale, normalMatrix, background });
  return viewFactsOf(store.getState(), slot);
}

/** A value unlike the default for each prop that changes the picture (a test fails below if one is missing). */
const CHANGED: Record<string, unknown> = {
  light: { position: [-2, 1, 4] },
  zoom: 2,
  material: 'jade',
  scale: [1.5, 0.5, 1],
  normalMatrix: 'model-view',
  rotation: [0, Math.sin(half(30)), 0, Math.cos(half(30))],
  background: '#ffffff',
  mode: 'lines',
  debug: { phong: { wireframe: true } },
};

/** Scene parts that only a model made by defineShadingModel takes: the facts are written as the store holds them. */
const CHANGED_FACTS: Record<string, Partial<ViewFacts>> = {
  uniforms: { uniforms: { phong: { uBands: 3, uTint: [1, 0.5, 0] } } },
};

describe('describeView', () => {
  it('says the issue example: model, mesh, material, light and turn, then how to turn and reset', () => {
    const facts = factsWith({ rotation: { phong: [0, Math.sin(half(30)), 0, Math.cos(half(30))] } });
    expect(describeView('phong', 'the teapot', facts)).toBe(
      `Phong shading of the teapot, gold, light at (3, 4, 5), turned 30° about y. ${VIEW_KEYS_SENTENCE}`,
    );
    expect(VIEW_KEYS_SENTENCE).toMatch(/arrow keys.*Home or 0/);
  });

  it('changes with every prop that changes the picture, the table scene parts among them', () => {
    const changed = [...SCENE_PROP_NAMES, 'mode', 'debug'];
    const plain = describeView('phong', 'the teapot', factsWith({}));
    for (const name of changed) {
      const facts = CHANGED_FACTS[name];
      if (!facts)
        expect(CHANGED, `no changed value for the scene prop ${name}: add one to this test`).toHaveProperty(name);
      const other = describeView(
        'phong',
        'the teapot',
        facts ? { ...factsWith({}), ...facts } : factsWith({ [name]: CHANGED[name] }),
      );
      expect(other, `the name does not follow ${name}`).not.toBe(plain);
    }
  });

  it('says each change in words', () => {
    const say = (props: Record<string, unknown>) => describeView('phong', 'the teapot', factsWith(props));
    expect(say({ light: { position: [-2, 1.25, 4], color: '#ff0000' } })).toContain('#ff0000 light at (-2, 1.25, 4)');
    expect(say({ zoom: 2 })).toContain('zoomed 2×');
    expect(say({ material: 'jade' })).toContain(', jade,');
    expect(say({ scale: [1.5, 0.5, 1] })).toContain('scaled (1.5, 0.5, 1)');
    expect(say({ normalMatrix: 'model-view' })).toContain('normals by the model-view matrix');
    expect(say({ background: '#ffffff' })).toContain('on #ffffff');
    expect(describeView('phong', 'the teapot', { ...factsWith({}), ...CHANGED_FACTS.uniforms })).toContain(
      'uBands 3, uTint (1, 0.5, 0)',
    );
    expect(say({ mode: 'points' })).toContain('drawn as points');
    expect(say({ debug: { phong: { normals: true, light: true } } })).toContain(
      'showing normals as colours, the light as a marker',
    );
    // Another model's debug views are not this one's.
    expect(say({ debug: { flat: { normals: true } } })).not.toContain('showing');
    expect(say({ material: { ambient: '#000000', diffuse: '#336699', specular: '#ffffff', shininess: 10 } })).toContain(
      'a custom material (diffuse #336699)',
    );
  });

  it('names a turn by its angle and axis', () => {
    expect(describeTurn([0, 0, 0, 1])).toBe('');
    expect(describeTurn([Math.sin(half(90)), 0, 0, Math.cos(half(90))])).toBe('turned 90° about x');
    expect(describeTurn([0, -Math.sin(half(10)), 0, Math.cos(half(10))])).toBe('turned 10° about -y');
    // The same turn written with the opposite sign.
    expect(describeTurn([0, 0, -Math.sin(half(45)), -Math.cos(half(45))])).toBe('turned 45° about z');
    const s = Math.sin(half(60)) / Math.SQRT2;
    expect(describeTurn([s, s, 0, Math.cos(half(60))])).toBe('turned 60° about (0.71, 0.71, 0)');
  });
});

describe('describeFigure and meshName', () => {
  it('names the figure after its models and mesh', () => {
    expect(describeFigure(['flat', 'gouraud', 'phong'], 'the teapot')).toBe(
      'Flat, Gouraud and Phong shading of the teapot',
    );
    expect(describeFigure(['phong'], 'bunny.obj')).toBe('Phong shading of bunny.obj');
  });

  it('calls a mesh by its built-in name, its file name or "the mesh"', () => {
    expect(meshName('teapot')).toBe('the teapot');
    expect(meshName('hollow-cylinder')).toBe('the hollow cylinder');
    expect(meshName('/meshes/bunny%20low.obj?v=2#x')).toBe('bunny low.obj');
    expect(meshName(new ArrayBuffer(8))).toBe('the mesh');
    expect(meshName(new File([''], 'cow.ply'))).toBe('cow.ply');
    expect(meshName([new File([''], 'scene.bin'), new File([''], 'scene.gltf')])).toBe('scene.gltf');
  });
});
