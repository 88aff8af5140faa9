import { useLayoutEffect, useMemo } from 'react';
import type { ShadingStore } from '../store/createShadingStore';
import { createShadingUniforms, writeShadingUniforms, type ShadingUniforms } from '../store/shadingUniforms';

/** The uniforms every viewport of the instance shares, written from the store on each change (one write serves all). */
export function useShadingUniforms(store: ShadingStore): ShadingUniforms {
  const uniforms = useMemo(createShadingUniforms, []);
  useLayoutEffect(() => {
    writeShadingUniforms(uniforms, store.getState());
    return store.subscribe((state, previous) => state.version !== previous.version && writeShadingUniforms(uniforms, state));
  }, [store, uniforms]);
  return uniforms;
}
