import { useCallback, useLayoutEffect, useMemo, useRef, useState, useSyncExternalStore } from 'react';
import { customModel, type ShadingModel } from '../models/shadingModels';
import { ShaderCompileError } from '../programs/ShaderCompileError';
import type { StudentProgram, StudentShaders } from '../props/shadersProp';
import type { PreparedShader } from '../programs/studentShaders';
import type { ShadingStore } from '../store/createShadingStore';
import { onFirstUse } from '../core/onFirstUse';

// Preparing student programs is code an app without the `shaders` prop never runs: loaded on first use, once a page.
type Preparation = typeof import('../programs/prepareStudentShader');
const preparation = onFirstUse<Preparation>(() => import('../programs/prepareStudentShader'));

/**
 * The `shaders` prop into the store: prepared (our includes resolved) when their text changes; a new text clears the
 * old failure, and an unknown include is a failure at once. Compile and link errors are found by the canvases while
 * drawing. Each new failure reaches `onError` once; returns every model's current failure, for its viewport to show.
 * The first time a page is given shaders, their preparation loads first; until it has run the store says
 * `shadersPending`, so no frame counts as showing the props.
 */
export function useStudentShaders(
  store: ShadingStore,
  given: StudentShaders,
  models: readonly ShadingModel[],
  onError: (error: Error) => void,
): Partial<Record<ShadingModel, ShaderCompileError>> {
  const [loadedHere, setLoadedHere] = useState(preparation.loaded);
  const errorRef = useRef(onError);
  errorRef.current = onError;
  // Another instance of the page may have loaded it since; an instance without shaders does not depend on it.
  // A model made by defineShadingModel is drawn from its own GLSL (withModelPrograms, with the preparation's code).
  const needed = Object.keys(given).length > 0 || models.some((model) => customModel(model));
  const code = needed ? (loadedHere ?? preparation.loaded) : null;
  // `shaders` is the resolved prop, the same object until its contents change (the component keeps it so); null while
  // the code that prepares them loads.
  const prepared = useMemo(() => {
    if (needed && !code) return null;
    const entries = Object.entries(code ? code.withModelPrograms(given, models) : given) as [
      ShadingModel,
      StudentProgram,
    ][];
    const result: Partial<Record<ShadingModel, PreparedShader | ShaderCompileError>> = {};
    for (const [model, pair] of entries) result[model] = (code as Preparation).prepareStudentShader(model, pair);
    return result;
  }, [given, models, needed, code]);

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
    if (prepared === null) {
      if (!store.getState().shadersPending) store.change({ shadersPending: true });
      let live = true;
      // A chunk that cannot load leaves the instance pending (it cannot show these props) and says why.
      preparation.load().then(
        (module) => live && setLoadedHere(module),
        (error: unknown) => live && errorRef.current(error instanceof Error ? error : new Error(String(error))),
      );
      return () => {
        live = false;
      };
    }
    const studentShaders: Partial<Record<ShadingModel, PreparedShader>> = {};
    const shaderErrors: Partial<Record<ShadingModel, ShaderCompileError>> = {};
    for (const [model, result] of Object.entries(prepared) as [ShadingModel, PreparedShader | ShaderCompileError][]) {
      if (result instanceof ShaderCompileError) shaderErrors[model] = result;
      else studentShaders[model] = result;
    }
    store.change({ studentShaders, shaderErrors, shadersPending: false });
    return undefined;
  }, [store, prepared]);

  const current = useCallback(() => store.getState().shaderErrors, [store]);
  return useSyncExternalStore(store.subscribe, current, current);
}
