import { useLayoutEffect, useRef } from 'react';
import { STORE_PROP_NAMES, sameValue, type ResolvedProps, type StoreProps } from '../props/propTable';
import type { ShadingStore } from '../store/createShadingStore';

/**
 * Props flow into the store (and the panel follows) in the commit that changes them, so `data-ready` is "false"
 * before any frame of the old props can be taken for the new ones. Only props that changed since the last commit
 * are written (compared with the table's `equal`), so a re-render with the same props keeps what the user did in
 * the panel.
 */
export function usePropsInStore(store: ShadingStore, resolved: ResolvedProps): void {
  const applied = useRef<Partial<StoreProps> | null>(null);
  useLayoutEffect(() => {
    const last = applied.current;
    const change: Record<string, unknown> = {};
    let changed = false;
    for (const name of STORE_PROP_NAMES) {
      if (last && sameValue(name, last[name], resolved[name])) continue;
      // On mount, only what differs from the store's own defaults.
      if (!last && sameValue(name, store.getState()[name], resolved[name])) continue;
      change[name] = resolved[name];
      changed = true;
    }
    applied.current = resolved;
    if (changed) store.change(change as Partial<StoreProps>);
  });
}
