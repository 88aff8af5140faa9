import { DEFAULT_MODELS, isShadingModel, type ShadingModel } from '../../models/shadingModels';
import { DEFAULT_LAB_SCENE, DEFAULT_LAB_STATE, starterTab } from './defaultLabState';
import type { LabConvention, LabScene, LabState } from './LabState';
import { starterBindings, starterSources } from './starters';

/** A copy of DEFAULT_LAB_SCENE that can be changed. */
const defaultScene = (): LabScene => ({
  ...DEFAULT_LAB_SCENE,
  light: { ...DEFAULT_LAB_SCENE.light, position: [...DEFAULT_LAB_SCENE.light.position] },
  rotation: [...DEFAULT_LAB_SCENE.rotation],
});

/** A new lab's state: DEFAULT_LAB_STATE with the starters of `convention` for `models` and their bindings. */
export function defaultLabState(
  convention: LabConvention = 'course',
  models: readonly ShadingModel[] = DEFAULT_MODELS,
): LabState {
  const sources: LabState['sources'] = {};
  for (const model of models) {
    const starter = starterSources(convention, model);
    if (starter) sources[model] = starter;
  }
  return {
    ...DEFAULT_LAB_STATE,
    models: [...models],
    sources,
    bindings: starterBindings(convention),
    convention,
    scene: defaultScene(),
    tab: starterTab(models),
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

/** `old` started again from the starters of `convention` (every model's text and the bindings); the scene, the config and the tab stay. */
export function withStarters(old: LabState, convention: LabConvention): LabState {
  return {
    ...defaultLabState(convention, old.models),
    scene: old.scene,
    configUrl: old.configUrl,
    sceneIndex: old.sceneIndex,
    tab: old.tab,
  };
}
