import { DEFAULT_MODELS, isShadingModel, type ShadingModel } from '../../models/shadingModels';
import { DEFAULT_LAB_SCENE } from './labDefaults';
import type { LabConvention, LabState } from './LabState';
import { starterBindings, starterSources } from './starters';

/** A new lab's state: the starters of `convention` for `models`, their bindings, the default scene. */
export function defaultLabState(
  convention: LabConvention = 'course',
  models: readonly ShadingModel[] = DEFAULT_MODELS,
): LabState {
  const sources: LabState['sources'] = {};
  for (const model of models) {
    const starter = starterSources(convention, model);
    if (starter) sources[model] = starter;
  }
  const first = models[0] ?? 'phong';
  return {
    version: 1,
    models: [...models],
    sources,
    bindings: starterBindings(convention),
    convention,
    scene: {
      ...DEFAULT_LAB_SCENE,
      light: { ...DEFAULT_LAB_SCENE.light, position: [...DEFAULT_LAB_SCENE.light.position] },
      rotation: [...DEFAULT_LAB_SCENE.rotation],
    },
    tab: `${first}.fragment`,
    configUrl: null,
    sceneIndex: 0,
  };
}

/** A partial state (a prop, an element's properties) completed from the defaults; models it names that do not exist are left out. */
export function completeLabState(partial: Partial<LabState> | undefined): LabState {
  const convention = partial?.convention === 'three' ? 'three' : 'course';
  const models = (partial?.models ?? Object.keys(partial?.sources ?? {})).filter(isShadingModel);
  const base = defaultLabState(convention, models.length > 0 ? models : DEFAULT_MODELS);
  return {
    ...base,
    ...partial,
    version: 1,
    models: base.models,
    sources: { ...base.sources, ...partial?.sources },
    bindings: partial?.bindings ?? base.bindings,
    scene: { ...base.scene, ...partial?.scene },
    tab: partial?.tab ?? base.tab,
  };
}
