import { useImperativeHandle, useRef, type Dispatch, type Ref, type SetStateAction } from 'react';
import type { ShadingModel } from '../models/shadingModels';
import { shareLinkOf } from './handIn/LabHandIn';
import { inspectLabPixel, type LabInspection } from './inspect/inspectLabPixel';
import type { LabReferences } from './run/labReferences';
import type { ModelRuns } from './run/ModelRun';
import { verdictEvent, type LabVerdictEvent } from './run/verdictEvent';
import { applyLabState } from './state/applyLabState';
import type { LabConfig } from './state/labConfig';
import type { LabState } from './state/LabState';

/** What a `ref` of `<ShaderLab>` can do. */
export interface ShaderLabHandle {
  /** The values behind pixel (x, y) of `model`'s pictures (canvas pixels, row 0 at the top), or null over the background or before any picture. */
  inspect(model: ShadingModel, x: number, y: number): LabInspection | null;
  /** The whole state: sources, bindings, scene. */
  getState(): LabState;
  /** Changes what `state` names (the sources of the models it gives, the bindings, a part of the scene…); the rest stays. */
  setState(state: Partial<LabState>): void;
  /** Each model's last verdict. */
  verdicts(): Partial<Record<ShadingModel, LabVerdictEvent>>;
  /** A link to this page that opens the lab as it is now (the state after `#s=`). */
  shareLink(base?: string): Promise<string>;
}

/** What the handle reads: the lab as it is at each call. */
export interface LabHandleInputs {
  state: LabState;
  setState: Dispatch<SetStateAction<LabState>>;
  config: LabConfig | null;
  runs: ModelRuns;
  references: LabReferences;
}

/** Gives `ref` the lab's handle (ShaderLabHandle), which reads the lab as it is when called. */
export function useLabHandle(ref: Ref<ShaderLabHandle> | undefined, inputs: LabHandleInputs): void {
  const latest = useRef(inputs);
  latest.current = inputs;
  useImperativeHandle(
    ref,
    () => ({
      inspect: (model, x, y) => inspectLabPixel(model, x, y, latest.current.runs[model], latest.current.references),
      getState: () => latest.current.state,
      shareLink: (base) => shareLinkOf(latest.current.state, base),
      setState: (partial) => latest.current.setState((old) => applyLabState(old, partial, latest.current.config)),
      verdicts: () => {
        const verdicts: Partial<Record<ShadingModel, LabVerdictEvent>> = {};
        for (const [model, run] of Object.entries(latest.current.runs))
          if (run?.verdict) verdicts[model as ShadingModel] = verdictEvent(run.verdict);
        return verdicts;
      },
    }),
    [],
  );
}
