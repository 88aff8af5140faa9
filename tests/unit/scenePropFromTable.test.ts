// Proves that one entry of the prop table makes a prop part of the scene everywhere: the test adds a prop that changes
// the picture (`exposure`, which scales the light's colour) to the table's store group by mocking that one module,
// edits no other file, and the grading config accepts it (a bad value gets the entry's sentence), its JSON Schema
// lists it, the reference renderer draws it (the CLI's reference cache and the lab's references pass it on), the CLI's
// page sets it (it sets every name of SCENE_PROP_NAMES), and the lab carries it from a config scene and counts it in
// its cache key. It does not draw it on a GPU: the GLSL side of a prop is its `uniforms` entry and the shader that
// reads it.
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { BufferGeometry } from 'three';
import { beforeAll, describe, expect, it, vi } from 'vitest';
import { createReferenceCache } from '../../packages/shading-viewports/src/cli/createReferenceCache';
import { checkGradingConfig, gradingJsonSchema } from '../../packages/shading-viewports/src/grading/checkGradingConfig';
import { createLabReferences } from '../../packages/shading-viewports/src/lab/run/labReferences';
import { activeScene } from '../../packages/shading-viewports/src/lab/scene/activeScene';
import { sceneKey, sceneProps, type ActiveScene } from '../../packages/shading-viewports/src/lab/scene/labScene';
import { DEFAULT_LAB_STATE } from '../../packages/shading-viewports/src/lab/state/defaultLabState';
import { loadMesh } from '../../packages/shading-viewports/src/mesh/loadMesh';
import { SCENE_PROP_NAMES } from '../../packages/shading-viewports/src/props/sceneProps';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference/renderReferenceFrame';
import type { ReferenceOptions } from '../../packages/shading-viewports/src/reference/referenceTypes';

vi.mock('../../packages/shading-viewports/src/props/storeProps', async (importOriginal) => {
  const actual = await importOriginal<typeof import('../../packages/shading-viewports/src/props/storeProps')>();
  const { numberProp } = await import('../../packages/shading-viewports/src/props/propKinds');
  const { scenePart } = await import('../../packages/shading-viewports/src/props/PropSpec');
  // The whole new prop: its entry, and what it does to the reference shaders' uniforms.
  const exposure = scenePart(
    numberProp({
      default: 1,
      attribute: 'exposure',
      propName: 'exposure',
      valid: (value) => value > 0,
      must: 'a positive number (1 = the light as it is)',
    }),
    {
      reference: (value, uniforms) => ({
        ...uniforms,
        lightColor: [uniforms.lightColor[0] * value, uniforms.lightColor[1] * value, uniforms.lightColor[2] * value],
      }),
    },
  );
  return { ...actual, STORE_PROPS: { ...actual.STORE_PROPS, exposure } };
});

const MODELS = { phong: { vertex: 'phong.vert.glsl', fragment: 'phong.frag.glsl' } };
const SCENE = { name: 'dim', mesh: 'sphere', width: 48, height: 40 };
const configOf = (scene: Record<string, unknown>) => {
  const { config, problems } = checkGradingConfig({ models: MODELS, scenes: [scene] }, '/course', (f) => f);
  if (!config) throw new Error(problems.map((p) => p.message).join('\n'));
  return config;
};
// The prop exists at run time only (the mock): its types are the test's own.
type WithExposure = ActiveScene & { exposure?: unknown };
const pixelsOf = (options: ReferenceOptions) => Array.from(renderReferenceFrame(options).pixels);

describe('a prop the table marks as changing the picture', () => {
  let geometry: BufferGeometry;
  beforeAll(async () => {
    geometry = await loadMesh('sphere');
  });

  it('is a scene prop, after those of the table itself', () => {
    expect(SCENE_PROP_NAMES).toEqual([
      'light',
      'zoom',
      'material',
      'scale',
      'normalMatrix',
      'rotation',
      'background',
      'uniforms',
      'exposure',
    ]);
  });

  it('is accepted by the grading config, refused with its own sentence, and listed in the JSON Schema', () => {
    expect(configOf({ ...SCENE, exposure: 0.5 }).scenes[0]).toMatchObject({ name: 'dim', exposure: 0.5 });
    const { problems } = checkGradingConfig({ models: MODELS, scenes: [{ ...SCENE, exposure: -1 }] }, '/c', (f) => f);
    expect(problems.map((p) => p.message)).toEqual([
      'scenes[0]: exposure must be a positive number (1 = the light as it is), got -1',
    ]);
    const schema = gradingJsonSchema() as { properties: { scenes: { items: { properties: object } } } };
    expect(Object.keys(schema.properties.scenes.items.properties)).toContain('exposure');
  });

  it("is drawn by the reference: the CLI's cache and the lab's references give the picture of a light half as bright", () => {
    const size = { model: 'phong' as const, width: 48, height: 40 };
    const halfLight = pixelsOf({ geometry, ...size, light: { position: [3, 4, 5], color: [0.5, 0.5, 0.5] } });
    const fullLight = pixelsOf({ geometry, ...size });
    expect(halfLight).not.toEqual(fullLight);

    const out = mkdtempSync(join(tmpdir(), 'shading-viewports-scene-prop-'));
    const cli = createReferenceCache(configOf({ ...SCENE, exposure: 0.5 }), [geometry], out);
    expect(Array.from(cli.correct(0, 'phong', 48, 40).frame.pixels)).toEqual(halfLight);
    const plain = createReferenceCache(configOf(SCENE), [geometry], out);
    expect(Array.from(plain.correct(0, 'phong', 48, 40).frame.pixels)).toEqual(fullLight);

    const config = { ...configOf({ ...SCENE, exposure: 0.5 }), url: 'http://localhost/config.json' };
    const scene: WithExposure = activeScene({ ...DEFAULT_LAB_STATE, sceneIndex: 0 }, config);
    const lab = createLabReferences();
    const { exposure: _exposure, ...unexposed } = scene;
    expect(scene.exposure).toBe(0.5);
    expect(pixelsOf({ ...lab.options(scene, geometry), ...size })).toEqual(
      pixelsOf({
        ...lab.options(unexposed, geometry),
        ...size,
        light: { ...scene.light, color: [0.5, 0.5, 0.5] },
      }),
    );
    lab.dispose();
  });

  it("is set on the CLI's page and the lab's component, and changes the lab's cache key", () => {
    const config = { ...configOf({ ...SCENE, exposure: 0.5 }), url: 'http://localhost/config.json' };
    const scene: WithExposure = activeScene({ ...DEFAULT_LAB_STATE, sceneIndex: 0 }, config);
    expect(scene.exposure).toBe(0.5);
    expect(sceneProps(scene).exposure).toBe(0.5);
    const brighter = { ...scene, exposure: 2 };
    expect(sceneKey(brighter, 'phong', 48, 40)).not.toBe(sceneKey(scene, 'phong', 48, 40));
    const { exposure: _exposure, ...without } = scene;
    expect(sceneKey(without, 'phong', 48, 40)).not.toBe(sceneKey(scene, 'phong', 48, 40));
  });
});
