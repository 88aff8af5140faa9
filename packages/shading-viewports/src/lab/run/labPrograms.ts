import type { StudentProgram } from '../../index';
import type { ShadingModel } from '../../models/shadingModels';
import { ownSource } from '../../programs/emptySource';
import { mergeBindings } from '../../grading/mergeBindings';
import type { ShaderBindings } from '../../props/bindingVocabulary';
import type { LabState } from '../state/LabState';

/** Each model's program as the viewports get it: the student's text (`ownSource`), the config's bindings with the student's over them. */
export type Programs = Partial<Record<ShadingModel, StudentProgram>>;

/** The programs of `state`; a model whose text and bindings did not change keeps its object (it is not compiled again). */
export function programsOf(
  state: Pick<LabState, 'sources' | 'bindings' | 'models'>,
  configBindings: ShaderBindings | null,
  previous: Programs,
): Programs {
  const bindings = configBindings ? mergeBindings(configBindings, state.bindings) : state.bindings;
  const next: Programs = {};
  for (const model of state.models) {
    const sources = state.sources[model];
    if (!sources) continue;
    const old = previous[model];
    // A source of no code is an error of its own, never a verdict on the package's shaders drawn in its place.
    const vertexShader = ownSource(sources.vertexShader, 'vertex', sources.fragmentShader);
    const fragmentShader = ownSource(sources.fragmentShader, 'fragment', sources.vertexShader);
    const same =
      old &&
      old.vertexShader === vertexShader &&
      old.fragmentShader === fragmentShader &&
      JSON.stringify(old.bindings) === JSON.stringify(bindings);
    next[model] = same ? old : { vertexShader, fragmentShader, bindings };
  }
  return next;
}
