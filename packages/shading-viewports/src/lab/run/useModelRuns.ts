import { useCallback, useEffect, useRef, useState, type RefObject } from 'react';
import type { ShadingModel } from '../../models/shadingModels';
import { describeFailure, noWebglEvent, type LabCompileEvent } from './compileEvent';
import { EMPTY_RUN, type ModelRun, type ModelRuns } from './ModelRun';
import { verdictEvent, type LabVerdictEvent } from './verdictEvent';

/** Where a run's events go. */
export interface RunListeners {
  onCompile?: (event: LabCompileEvent) => void;
  onVerdict?: (event: LabVerdictEvent) => void;
}

/** The events of one model's run going from `before` to `after`, in the order they are fired. */
function runEvents(model: ShadingModel, before: ModelRun, after: ModelRun) {
  const events: Array<['compile', LabCompileEvent] | ['verdict', LabVerdictEvent]> = [];
  if (after.status === 'unavailable' && before.status !== 'unavailable') events.push(['compile', noWebglEvent(model)]);
  if (after.status === 'error' && before.status !== 'error') {
    const errors = after.error ? describeFailure(after.error) : [];
    events.push(['compile', { model, ok: false, errors }]);
  }
  // Vertex colours are the package's own picture against its own reference: no verdict on the student.
  if (after.status === 'ok' && after.verdict && after.verdict !== before.verdict && after.scene?.mode !== 'colors') {
    if (before.status !== 'ok') events.push(['compile', { model, ok: true, errors: [] }]);
    events.push(['verdict', verdictEvent(after.verdict)]);
  }
  return events;
}

/**
 * Each model's run, changed through `onRun`. The `compile` and `verdict` events are fired from an effect, once per
 * change that has been shown (never from inside a state updater, which React may call twice).
 */
export function useModelRuns(listeners: RefObject<RunListeners>) {
  const [runs, setRuns] = useState<ModelRuns>({});
  const onRun = useCallback(
    (model: ShadingModel, update: (run: ModelRun) => ModelRun) =>
      setRuns((old) => {
        const after = update(old[model] ?? EMPTY_RUN);
        return after === old[model] ? old : { ...old, [model]: after };
      }),
    [],
  );
  const reported = useRef<ModelRuns>({});
  useEffect(() => {
    const before = reported.current;
    reported.current = runs;
    for (const [model, after] of Object.entries(runs) as Array<[ShadingModel, ModelRun]>) {
      if (after === before[model]) continue;
      for (const [type, event] of runEvents(model, before[model] ?? EMPTY_RUN, after)) {
        if (type === 'compile') listeners.current.onCompile?.(event);
        else listeners.current.onVerdict?.(event);
      }
    }
  }, [runs, listeners]);
  return { runs, onRun };
}
