import { useState, type Dispatch, type SetStateAction } from 'react';
import { sameData } from '../../props/describe';
import type { LabConfig } from './labConfig';
import type { LabState } from './LabState';
import { applyLabState } from './applyLabState';
import { completeLabState } from './completeLabState';
import { stateWithConfig } from './stateWithConfig';
import { useLabConfig } from './useLabConfig';

/** The parts of `next` that differ from `previous`: the keys, and within `sources` and `scene` each model and field. */
function changedParts(previous: Partial<LabState> | undefined, next: Partial<LabState>): Partial<LabState> {
  const changed: Record<string, unknown> = {};
  for (const [key, value] of Object.entries(next)) {
    const before = (previous as Record<string, unknown> | undefined)?.[key];
    if (sameData(before, value)) continue;
    if ((key === 'sources' || key === 'scene') && value && typeof value === 'object') {
      const parts = Object.entries(value).filter(
        ([part, v]) => !sameData((before as Record<string, unknown> | undefined)?.[part], v),
      );
      changed[key] = Object.fromEntries(parts);
    } else changed[key] = value;
  }
  return changed as Partial<LabState>;
}

/** The lab's state and its grading config. */
export interface LabStateHook {
  state: LabState;
  setState: Dispatch<SetStateAction<LabState>>;
  config: LabConfig | null;
  configError: string | null;
  /** A config is wanted and its scenes are not known yet: nothing is drawn or judged until they are. */
  configPending: boolean;
}

/**
 * The lab's state: `initialState` completed from the starters at first; afterwards a new `initialState` changes only
 * what differs from the last one (setting `sources` leaves the scene and the config's scene as they are). The grading
 * config (`configUrl`, else the state's) is loaded, and once it is, the state takes its models and one of its scenes
 * in the same render, before anything is drawn of it.
 */
export function useLabState(
  initialState: Partial<LabState> | undefined,
  configUrl: string | null,
  onError: (error: Error) => void,
  allowModelOrigins?: readonly string[],
): LabStateHook {
  const [state, setState] = useState<LabState>(() => completeLabState(initialState));
  const wanted = configUrl ?? state.configUrl;
  const { config, error, pending } = useLabConfig(wanted, onError, allowModelOrigins);
  const [seen, setSeen] = useState({ initialState, config });
  if (seen.initialState !== initialState || seen.config !== config) {
    setSeen({ initialState, config });
    const arrived = config !== seen.config ? config : null;
    const changed =
      seen.initialState !== initialState && initialState ? changedParts(seen.initialState, initialState) : null;
    setState((old) => {
      let next = arrived && wanted ? stateWithConfig(old, arrived, wanted) : old;
      if (changed && Object.keys(changed).length > 0) next = applyLabState(next, changed, config);
      return next;
    });
  }
  return { state, setState, config, configError: error, configPending: pending };
}
