import { type RefObject, useEffect, useMemo, useRef } from 'react';
import type { ShadingModel } from '../models/shadingModels';
import type { ShadingState, ShadingStore } from '../store/createShadingStore';
import { onFirstUse } from '../core/onFirstUse';
import type { ViewFacts } from './describeView';
import { shortViewName } from './figureName';

// The sentences of the names, in a chunk of their own: loaded when the first viewport mounts.
const viewNames = onFirstUse(() => import('./describeView'));

/** How long the state must stay still before the name follows it (a screen reader is not told every arrow press). */
export const NAME_DELAY_MS = 400;

/** The facts of `slot`'s picture in a state of the store. */
export function viewFactsOf(state: ShadingState, slot: number): ViewFacts {
  const turn = state.rotations[slot];
  return {
    mode: state.mode,
    debug: state.debug,
    material: state.material,
    light: state.light,
    rotation: state.rotation,
    zoom: state.zoom,
    scale: state.scale,
    normalMatrix: state.normalMatrix,
    background: state.background,
    uniforms: state.uniforms,
    turn: turn ? [turn.x, turn.y, turn.z, turn.w] : [0, 0, 0, 1],
  };
}

/** The name of `slot`'s picture in `state`: in full once describeView has loaded. */
function nameIn(state: ShadingState, slot: number, model: ShadingModel, mesh: string): string {
  return viewNames.loaded?.describeView(model, mesh, viewFactsOf(state, slot)) ?? shortViewName(model, mesh);
}

/**
 * The accessible name of viewport `slot`, following the store: a change shows in the name once the state has been
 * still for NAME_DELAY_MS, and not while `busy()` (a drag in progress) says to wait. Returns the name of the first
 * render (a new model or mesh renders anew); later names are written on `canvasRef`'s element directly, so that a
 * slider or a turn never renders the component tree again.
 */
export function useViewName(
  store: ShadingStore,
  slot: number,
  model: ShadingModel,
  mesh: string,
  busy: () => boolean,
  canvasRef: RefObject<HTMLCanvasElement | null>,
): string {
  const busyRef = useRef(busy);
  busyRef.current = busy;
  useEffect(() => {
    const show = () => canvasRef.current?.setAttribute('aria-label', nameIn(store.getState(), slot, model, mesh));
    let mounted = true;
    if (!viewNames.loaded)
      viewNames.load().then(
        () => mounted && show(),
        () => {},
      );
    let timer: ReturnType<typeof setTimeout> | undefined;
    const follow = () => {
      clearTimeout(timer);
      timer = setTimeout(() => (busyRef.current() ? follow() : show()), NAME_DELAY_MS);
    };
    // A new model or mesh is named at once; the store's changes after a pause.
    show();
    const unsubscribe = store.subscribe(follow);
    return () => {
      mounted = false;
      clearTimeout(timer);
      unsubscribe();
    };
  }, [store, slot, model, mesh, canvasRef]);
  return useMemo(() => nameIn(store.getState(), slot, model, mesh), [store, slot, model, mesh]);
}
