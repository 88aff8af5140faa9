import { useCallback, useRef, useState, type KeyboardEvent, type PointerEvent } from 'react';

/** The editor's share of the lab's width, in percent: at least half, at most three quarters. */
export const EDITOR_SHARE = { min: 50, max: 75, initial: 50, step: 5 } as const;

const clamp = (share: number) => Math.min(EDITOR_SHARE.max, Math.max(EDITOR_SHARE.min, Math.round(share)));

/** The editor's share of the width (percent) and its setter, kept by the lab (not in the state: it is the screen's). */
export function useEditorShare() {
  return useState<number>(EDITOR_SHARE.initial);
}

/**
 * The bar between the pictures (left) and the editor (right) on a wide screen: a focusable separator. The left and
 * right arrow keys move it by 5 % (left: a wider editor), Home and End to the editor's narrowest and widest; a drag
 * moves it with the pointer.
 */
export function LabSplitter({ share, onShare }: { share: number; onShare: (share: number) => void }) {
  const drag = useRef<number | null>(null);
  const onKeyDown = (event: KeyboardEvent<HTMLDivElement>) => {
    const next =
      event.key === 'ArrowLeft'
        ? share + EDITOR_SHARE.step
        : event.key === 'ArrowRight'
          ? share - EDITOR_SHARE.step
          : event.key === 'Home'
            ? EDITOR_SHARE.min
            : event.key === 'End'
              ? EDITOR_SHARE.max
              : null;
    if (next === null) return;
    event.preventDefault();
    onShare(clamp(next));
  };
  const onPointer = useCallback(
    (event: PointerEvent<HTMLDivElement>) => {
      if (event.type === 'pointerdown') {
        event.currentTarget.setPointerCapture?.(event.pointerId);
        drag.current = event.pointerId;
        return;
      }
      if (event.type !== 'pointermove') {
        drag.current = null;
        return;
      }
      if (drag.current !== event.pointerId) return;
      const lab = event.currentTarget.parentElement?.getBoundingClientRect();
      if (lab && lab.width > 0) onShare(clamp((100 * (lab.right - event.clientX)) / lab.width));
    },
    [onShare],
  );
  return (
    <div
      className="sv-lab-splitter"
      role="separator"
      aria-orientation="vertical"
      aria-label="Editor width"
      aria-valuemin={EDITOR_SHARE.min}
      aria-valuemax={EDITOR_SHARE.max}
      aria-valuenow={share}
      aria-valuetext={`editor ${share} % of the width: left and right arrow keys to change`}
      tabIndex={0}
      data-lab-splitter=""
      onKeyDown={onKeyDown}
      onPointerDown={onPointer}
      onPointerMove={onPointer}
      onPointerUp={onPointer}
      onPointerCancel={onPointer}
    />
  );
}
