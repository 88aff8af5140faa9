import { useEffect, useState } from 'react';
import type { LabConfig } from '../state/labConfig';
import type { LabState } from '../state/LabState';
import { programsOf, type Programs } from './labPrograms';

/** The time after the last keystroke at which the lab compiles again. */
export const COMPILE_DELAY_MS = 300;

/**
 * The programs handed to the viewports: COMPILE_DELAY_MS after the last change of the text, the bindings or the
 * models; at once with a new config (its bindings under the student's), so that nothing is drawn without them.
 */
export function usePrograms(state: LabState, config: LabConfig | null): Programs {
  const { sources, bindings, models } = state;
  const [built, setBuilt] = useState(() => ({ config, programs: programsOf(state, config?.bindings ?? null, {}) }));
  useEffect(() => {
    const timer = setTimeout(
      () =>
        setBuilt((old) =>
          old.config === config
            ? { config, programs: programsOf({ sources, bindings, models }, config?.bindings ?? null, old.programs) }
            : old,
        ),
      COMPILE_DELAY_MS,
    );
    return () => clearTimeout(timer);
  }, [sources, bindings, models, config]);
  if (built.config === config) return built.programs;
  const now = { config, programs: programsOf({ sources, bindings, models }, config?.bindings ?? null, built.programs) };
  setBuilt(now);
  return now.programs;
}
