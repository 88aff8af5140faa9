import { button, useControls } from 'leva';
import { useRef } from 'react';
import type { LevaStore, Schema } from './useBoundControls';

/** What the panel's buttons do. */
export interface PanelActions {
  /** Puts every view back where the `rotation` prop starts it (what a double-click on a view does for that view). */
  resetView: () => void;
  /** Downloads the PNG export. */
  exportPng: () => void;
  /** Copies the embed code and opens its box. */
  embedCode: () => void;
}

/** The labels of the panel's buttons, in their order. */
export const ACTION_LABELS: Readonly<Record<keyof PanelActions, string>> = {
  resetView: 'reset view',
  exportPng: 'export PNG',
  embedCode: 'embed code',
};

/** The panel's buttons, in `levaStore` (their own, after the debug folders); each calls the latest `actions`. */
export function usePanelActions(levaStore: LevaStore, suffix: string, actions: PanelActions) {
  const latest = useRef(actions);
  latest.current = actions;
  useControls(
    (): Schema =>
      Object.fromEntries(
        (Object.keys(ACTION_LABELS) as (keyof PanelActions)[]).map((key) => [
          // leva labels a button with its key unless told otherwise.
          `${key}${suffix}`,
          { ...button(() => latest.current[key]()), label: ACTION_LABELS[key] },
        ]),
      ),
    { store: levaStore },
  );
}
