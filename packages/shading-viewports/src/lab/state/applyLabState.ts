import { isShadingModel } from '../../models/shadingModels';
import type { LabConfig } from './labConfig';
import { sceneFromConfig } from './sceneFromConfig';
import { shownSceneIndex } from './stateWithConfig';
import type { LabState } from './LabState';
import { starterSources } from './starters';

/**
 * `old` changed only in what `partial` names: sources of the models it names (the others keep theirs), the bindings,
 * the scene's parts it gives, the models, the tab, the config. With a config loaded, a new `sceneIndex` shows that
 * config scene (its mesh, light and material too, unless `partial` also gives a scene); the size of a config scene is
 * the config's whatever `partial` says (activeScene).
 */
export function applyLabState(old: LabState, partial: Partial<LabState>, config: LabConfig | null): LabState {
  const next: LabState = { ...old, ...partial, version: 1 };
  if (partial.sources) next.sources = { ...old.sources, ...partial.sources };
  if (partial.scene) next.scene = { ...old.scene, ...partial.scene };
  if (partial.models) {
    const models = partial.models.filter(isShadingModel);
    next.models = models.length > 0 ? models : old.models;
    for (const model of next.models)
      next.sources[model] ??= starterSources(next.convention, model) ?? { vertexShader: '', fragmentShader: '' };
  }
  if (config && partial.sceneIndex !== undefined && partial.sceneIndex !== old.sceneIndex) {
    next.sceneIndex = shownSceneIndex(config, partial.sceneIndex);
    if (!partial.scene) next.scene = sceneFromConfig(config, next.sceneIndex, next.scene);
  }
  return next;
}
