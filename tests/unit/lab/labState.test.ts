// Proves what the lab does to its state when a page sets a property or a config arrives: a partial state changes only
// what it names (one model's sources, the bindings, the tab), the config's scene and sceneIndex stay; a new sceneIndex
// shows that config scene; the scene drawn is the config scene at the config's size whatever size the state says, named
// as the config names it until the student changes it. It does not draw anything (labParity.spec.ts does, in Chromium).
import { describe, expect, it } from 'vitest';
import { checkGradingConfig } from '../../../packages/shading-viewports/src/grading/checkGradingConfig';
import { activeScene } from '../../../packages/shading-viewports/src/lab/scene/activeScene';
import { applyLabState } from '../../../packages/shading-viewports/src/lab/state/applyLabState';
import { completeLabState } from '../../../packages/shading-viewports/src/lab/state/completeLabState';
import type { LabConfig } from '../../../packages/shading-viewports/src/lab/state/labConfig';
import { stateWithConfig } from '../../../packages/shading-viewports/src/lab/state/stateWithConfig';

const URL_OF_CONFIG = 'https://course.example/grading.config.json';
const { config: checked, problems } = checkGradingConfig(
  {
    models: { phong: { vertex: 'p.vert', fragment: 'p.frag' }, gouraud: { vertex: 'g.vert', fragment: 'g.frag' } },
    scenes: [
      { name: 'sphere, light 10,0,10', mesh: 'sphere', width: 321, height: 207.5, light: { position: [10, 0, 10] } },
      { name: 'cube, ruby', mesh: 'cube', width: 199.25, height: 333, material: 'ruby', zoom: 1.2 },
    ],
  },
  URL_OF_CONFIG,
  (file) => file,
);
const config = { ...checked!, url: URL_OF_CONFIG } as LabConfig;
const loaded = () => stateWithConfig(completeLabState(undefined), config, URL_OF_CONFIG);

describe('the lab state with a config', () => {
  it('is built from a config that checks', () => {
    expect(problems).toEqual([]);
  });

  it('takes the config’s models and first scene when the config arrives', () => {
    const state = loaded();
    expect(state.models).toEqual(['phong', 'gouraud']);
    expect(state.sceneIndex).toBe(0);
    expect([state.scene.mesh, state.scene.width, state.scene.height]).toEqual(['sphere', 321, 207.5]);
    expect(state.scene.light.position).toEqual([10, 0, 10]);
  });

  it('changes only what a partial state names: sources of one model, the bindings, the tab', () => {
    const before = loaded();
    const phong = { vertexShader: 'v', fragmentShader: 'f' };
    const bindings = { uniforms: { uKa: 'ambient' as const } };
    const after = applyLabState(before, { sources: { phong }, bindings, tab: 'phong.fragment' }, config);
    expect(after.sources.phong).toEqual(phong);
    expect(after.sources.gouraud).toBe(before.sources.gouraud);
    expect(after.bindings).toEqual(bindings);
    expect(after.tab).toBe('phong.fragment');
    expect(after.scene).toEqual(before.scene);
    expect(after.sceneIndex).toBe(0);
    expect(after.models).toEqual(before.models);
  });

  it('shows config scene n for a partial state of sceneIndex n', () => {
    const after = applyLabState(loaded(), { sceneIndex: 1 }, config);
    expect(after.sceneIndex).toBe(1);
    expect([after.scene.mesh, after.scene.material, after.scene.zoom]).toEqual(['cube', 'ruby', 1.2]);
    expect(activeScene(after, config)).toMatchObject({ name: 'cube, ruby', width: 199.25, height: 333 });
  });

  it('draws a config scene at the config’s size whatever size the state says, under the config’s name', () => {
    const state = applyLabState(loaded(), { scene: { width: 300, height: 300 } as never }, config);
    expect(activeScene(state, config)).toMatchObject({ name: 'sphere, light 10,0,10', width: 321, height: 207.5 });
  });

  it('names a verdict’s scene for what was drawn: the config scene changed in the lab is said so', () => {
    const state = loaded();
    const moved = { ...state, scene: { ...state.scene, light: { ...state.scene.light, position: [1, 2, 3] } } };
    expect(activeScene(moved as typeof state, config).name).toBe('sphere, light 10,0,10 (changed in the lab)');
    expect(activeScene(state, null)).toMatchObject({ name: 'lab scene', width: 321, height: 207.5 });
  });

  it('keeps the scene of a state already made on the same config (a share link), and resets any other', () => {
    const turned = {
      ...loaded(),
      scene: { ...loaded().scene, rotation: [0, 0.6, 0, 0.8] as [number, number, number, number] },
    };
    expect(stateWithConfig(turned, config, URL_OF_CONFIG).scene.rotation).toEqual([0, 0.6, 0, 0.8]);
    const other = { ...turned, configUrl: 'https://course.example/other.json' };
    expect(stateWithConfig(other, config, URL_OF_CONFIG).scene.rotation).toEqual([0, 0, 0, 1]);
  });
});
