import { SHADING_MODEL_LABELS, type ShadingModel } from '../../models/shadingModels';
import type { ModelRuns } from './ModelRun';

/** What the live region says: each model's verdict (and the mistake it looks like), then each failure's first lines. */
export function labAnnouncement(models: readonly ShadingModel[], runs: ModelRuns): string {
  const verdicts = models.map((model) => {
    const run = runs[model];
    if (run?.status !== 'ok' || !run.verdict || run.scene?.mode === 'colors') return '';
    const looks = run.diagnosis ? `: looks like ${run.diagnosis.mistake.description}` : '';
    const word = !run.verdict.judged
      ? 'is not judged here (too few pixels to compare)'
      : run.verdict.passed
        ? 'passes'
        : 'fails';
    return `${SHADING_MODEL_LABELS[model]} ${word}${looks}.`;
  });
  const failures = models
    .filter((model) => runs[model]?.status === 'error')
    .map(
      (model) =>
        `${SHADING_MODEL_LABELS[model]}: ${(runs[model]?.error?.message ?? '').split('\n').slice(0, 3).join(' ')}`,
    );
  return [...verdicts.filter(Boolean), ...failures].join('\n');
}
