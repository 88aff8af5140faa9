import { useCallback, useRef, type RefObject } from 'react';
import { embedCode as makeEmbedCode, type EmbedCode, type EmbedCodeOptions } from '../export/embedCode';
import type { ResolvedProps } from '../props/propTable';
import type { ShadingStore } from '../store/createShadingStore';
import { layoutSize } from '../viewport/layoutSize';

/**
 * The handle's `embedCode()`: it reads the store at the moment it is called (the panel's changes, each viewport's
 * rotation) and the latest resolved props; the root's size gives the iframe its shape.
 */
export function useEmbedCode(
  store: ShadingStore,
  resolved: ResolvedProps,
  rootRef: RefObject<HTMLElement | null>,
): (options?: EmbedCodeOptions) => EmbedCode {
  const latest = useRef(resolved);
  latest.current = resolved;
  return useCallback(
    (options?: EmbedCodeOptions) => {
      const root = rootRef.current;
      return makeEmbedCode(
        { resolved: latest.current, state: store.getState(), size: root ? layoutSize(root) : undefined },
        options,
      );
    },
    [store, rootRef],
  );
}
