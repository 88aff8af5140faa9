import { startTransition, useCallback, useLayoutEffect, useRef, useState, type RefObject } from 'react';
import type { ShadingStore } from '../store/createShadingStore';

/** The instance's readiness, as `useReadiness` keeps it. */
export interface Readiness {
  /** Each canvas calls this after a frame with the store version it showed. */
  onDrawn: (slot: number, version: number) => void;
  /** True from the first picture on (the panel is mounted then). */
  firstPictureShown: boolean;
}

/**
 * `data-ready` on the root: each canvas reports the store version of its last frame, and the root is ready when all
 * `slotCount` of them have drawn the latest version of a mesh that is not pending, with the `shaders` prop prepared.
 * Written to the DOM directly (a drag flips it every frame, which asks nothing of React); `onReady` is called each time
 * it turns true.
 */
export function useReadiness(
  store: ShadingStore,
  rootRef: RefObject<HTMLElement | null>,
  slotCount: number,
  onReady: () => void,
): Readiness {
  const drawn = useRef<number[]>([]);
  const slots = useRef(slotCount);
  slots.current = slotCount;
  const ready = useRef(false);
  const [firstPictureShown, setFirstPictureShown] = useState(false);
  const firstPicture = useRef(false);
  const onReadyRef = useRef(onReady);
  onReadyRef.current = onReady;

  const update = useCallback(() => {
    const state = store.getState();
    let now = !state.meshPending && !state.shadersPending && state.mesh !== null;
    for (let slot = 0; now && slot < slots.current; slot++) now = drawn.current[slot] === state.version;
    if (now === ready.current) return;
    ready.current = now;
    rootRef.current?.setAttribute('data-ready', String(now));
    if (!now) return;
    // Once: later frames have nothing to ask of React.
    if (!firstPicture.current) startTransition(() => setFirstPictureShown(true));
    firstPicture.current = true;
    onReadyRef.current();
  }, [store, rootRef]);

  // Every change of the store makes the current pictures stale until each canvas has drawn it.
  useLayoutEffect(
    () => store.subscribe((state, previous) => state.version !== previous.version && update()),
    [store, update],
  );

  const onDrawn = useCallback(
    (slot: number, version: number) => {
      drawn.current[slot] = version;
      update();
    },
    [update],
  );
  return { onDrawn, firstPictureShown };
}
