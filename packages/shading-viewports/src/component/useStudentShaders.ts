import { useCallback, useLayoutEffect, useMemo, useSyncExternalStore } from 'react';
import type { ShadingModel } from '../core/shadingModels';
import { ShaderCompileError } from '../programs/ShaderCompileError';
import type { ShaderPair } from '../programs/shaderSources';
import { prepareStudentShader, type PreparedShader } from '../programs/studentShaders';
import type { ShadingStore } from '../store/createShadingStore';

/**
 * The `shaders` prop into the store: prepared (our includes resolved) when their text changes; a new text clears the
 * old failure, and an unknown include is a failure at once. Compile and link errors are found by the canvases while
 * drawing. Each new failure reaches `onError` once; returns every model's current failure, for its viewport to show.
 */
export function useStudentShaders(
  store: ShadingStore,
  shaders: Partial<Record<ShadingModel, ShaderPair>>,
  onError: (error: Error) => void,
): Partial<Record<ShadingModel, ShaderCompileError>> {
  // `shaders` is the resolved prop, the same object until its contents change (the component keeps it so).
  const prepared = useMemo(() => {
    const result: Partial<Record<ShadingModel, PreparedShader | ShaderCompileError>> = {};
    for (const [model, pair] of Object.entries(shaders) as [ShadingModel, ShaderPair][]) result[model] = prepareStudentShader(model, pair);
    return result;
  }, [shaders]);

  // onError once per failure, outside three's render; subscribed before the first change below, which may hold one.
  useLayoutEffect(
    () =>
      store.subscribe((state, previous) => {
        for (const error of Object.values(state.shaderErrors)) {
          if (error && !Object.values(previous.shaderErrors).includes(error)) queueMicrotask(() => onError(error));
        }
      }),
    [store, onError],
  );

  useLayoutEffect(() => {
    const studentShaders: Partial<Record<ShadingModel, PreparedShader>> = {};
    const shaderErrors: Partial<Record<ShadingModel, ShaderCompileError>> = {};
    for (const [model, result] of Object.entries(prepared) as [ShadingModel, PreparedShader | ShaderCompileError][]) {
      if (result instanceof ShaderCompileError) shaderErrors[model] = result;
      else studentShaders[model] = result;
    }
    store.change({ studentShaders, shaderErrors });
  }, [store, prepared]);

  const current = useCallback(() => store.getState().shaderErrors, [store]);
  return useSyncExternalStore(store.subscribe, current, current);
}
