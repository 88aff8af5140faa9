import type { ShadingModel } from '../../models/shadingModels';
import type { LabState } from './LabState';
import { starterSources } from './starters';
import type { LabConfig } from './labConfig';
import { sceneFromConfig } from './sceneFromConfig';

/** The first config scene a student may see (not `hidden`), or 0. */
export function shownSceneIndex(config: LabConfig, wanted: number): number {
  if (config.scenes[wanted]?.hidden === false) return wanted;
  return Math.max(
    0,
    config.scenes.findIndex((scene) => !scene.hidden),
  );
}

/**
 * The state once the grading config at `url` has loaded: its models (a model without text starts from its starter)
 * and one of its scenes. A state that was already on this config (a share link, a page restoring its state) keeps its
 * scene and `sceneIndex`, unless that scene is hidden; any other starts on the config's first shown scene.
 */
export function stateWithConfig(old: LabState, config: LabConfig, url: string): LabState {
  const index = shownSceneIndex(config, old.sceneIndex);
  const kept = old.configUrl === url && index === old.sceneIndex;
  const models = Object.keys(config.models) as ShadingModel[];
  const sources = { ...old.sources };
  for (const model of models)
    sources[model] ??= starterSources(old.convention, model) ??
      config.starters?.[model] ?? { vertexShader: '', fragmentShader: '' };
  return {
    ...old,
    configUrl: url,
    sceneIndex: index,
    scene: kept ? old.scene : sceneFromConfig(config, index, old.scene),
    models,
    sources,
  };
}
