import { DEFAULT_MODELS, type ShadingModel } from '../../models/shadingModels';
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

/** The tab of a share link that names none: the first model's vertex shader (the first tab). */
export function firstTab(models: readonly ShadingModel[]): string {
  return `${models[0] ?? 'flat'}.vertex`;
}

/** The tab a new lab opens on: the first model's fragment shader, where the starters leave the lighting to write. */
export function starterTab(models: readonly ShadingModel[]): string {
  return `${models[0] ?? 'flat'}.fragment`;
}

/**
 * The lab's state with nothing of the student's in it: the course's three models, no sources, no bindings, no config.
 * A share link's missing parts are taken from it;
 * a new lab is this with the starters filled in (completeLabState).
 */
export const DEFAULT_LAB_STATE: Readonly<LabState> = Object.freeze<LabState>({
  version: 1,
  models: [...DEFAULT_MODELS],
  sources: {},
  bindings: {},
  convention: 'course',
  scene: DEFAULT_LAB_SCENE,
  tab: firstTab(DEFAULT_MODELS),
  configUrl: null,
  sceneIndex: 0,
});
