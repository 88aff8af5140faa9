import { DEFAULT_MODELS } from '../../models/shadingModels';
import type { LabScene, LabState } from './LabState';

/**
 * The lab's scene when a link or a hand-in gives none: the component's own defaults (light at [3, 4, 5], white; the
 * gold material; zoom 1; no rotation) on the teapot, each picture 300 × 300 CSS pixels.
 */
export const DEFAULT_LAB_SCENE: Readonly<LabScene> = Object.freeze<LabScene>({
  mesh: 'teapot',
  light: { position: [3, 4, 5], color: '#ffffff' },
  material: 'gold',
  zoom: 1,
  rotation: [0, 0, 0, 1],
  width: 300,
  height: 300,
});

/** The lab's state before the student writes anything: the course's three models, no sources, no bindings, no config. */
export const DEFAULT_LAB_STATE: Readonly<LabState> = Object.freeze<LabState>({
  version: 1,
  models: [...DEFAULT_MODELS],
  sources: {},
  bindings: {},
  convention: 'course',
  scene: DEFAULT_LAB_SCENE,
  tab: `${DEFAULT_MODELS[0] ?? 'flat'}.vertex`,
  configUrl: null,
  sceneIndex: 0,
});
