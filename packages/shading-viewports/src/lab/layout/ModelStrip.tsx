import { SHADING_MODEL_LABELS, type ShadingModel } from '../../models/shadingModels';
import type { ModelRuns } from '../run/ModelRun';

/** A model's state in a word, as its title says it. */
function verdictWord(runs: ModelRuns, model: ShadingModel): string {
  const run = runs[model];
  if (!run || run.status === 'compiling') return 'drawing…';
  if (run.status === 'unavailable') return 'no WebGL';
  if (run.status === 'error') return 'does not compile';
  if (run.scene?.mode === 'colors') return 'no verdict';
  if (!run.verdict) return 'drawing…';
  return !run.verdict.judged ? 'not judged here' : run.verdict.passed ? 'pass' : 'fail';
}

export interface ModelStripProps {
  models: readonly ShadingModel[];
  runs: ModelRuns;
  /** The model whose shaders the editor shows (its pictures come first). */
  edited: ShadingModel;
  onEdit: (model: ShadingModel) => void;
}

/**
 * Every model at a glance: one button per model with its verdict, the edited one pressed. Choosing one opens its
 * shaders in the editor and puts its pictures first.
 */
export function ModelStrip({ models, runs, edited, onEdit }: ModelStripProps) {
  return (
    <div className="sv-lab-strip" role="group" aria-label="Models: choose the one to edit">
      {models.map((model) => {
        const word = verdictWord(runs, model);
        return (
          <button
            key={model}
            type="button"
            aria-pressed={model === edited}
            data-lab-strip={model}
            data-lab-strip-verdict={word}
            onClick={() => onEdit(model)}
          >
            {SHADING_MODEL_LABELS[model]}: <span className="sv-lab-strip-word">{word}</span>
          </button>
        );
      })}
    </div>
  );
}
