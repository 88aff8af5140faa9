import { useRef } from 'react';
import type { LoadMeshOptions } from '../mesh/LoadMeshOptions';
import { LOAD_PROP_NAMES, PROP_NAMES, sameValue, type ResolvedProps } from '../props/propTable';

/** The load props that are options of `loadMesh` (all but the mesh itself). */
const LOADER_OPTIONS = LOAD_PROP_NAMES.filter((name): name is Exclude<typeof name, 'mesh'> => name !== 'mesh');

/**
 * The resolved props, each value kept as the same object while it draws the same (the table's `equal`), so effects
 * and memos can depend on the values themselves: a new `material` object with the same numbers changes nothing.
 */
export function useStableProps(fresh: ResolvedProps): ResolvedProps {
  const kept = useRef<ResolvedProps | null>(null);
  const last = kept.current;
  if (last && PROP_NAMES.every((name) => sameValue(name, last[name], fresh[name]))) return last;
  const next = { ...fresh } as Record<string, unknown>;
  if (last) for (const name of PROP_NAMES) if (sameValue(name, last[name], fresh[name])) next[name] = last[name];
  kept.current = next as ResolvedProps;
  return kept.current;
}

/** The loader's options from the resolved props (those set), the same object until one of them changes. */
export function useLoadOptions(resolved: ResolvedProps): Omit<LoadMeshOptions, 'signal'> {
  const kept = useRef<{ values: unknown[]; options: Omit<LoadMeshOptions, 'signal'> } | null>(null);
  const values = LOADER_OPTIONS.map((name) => resolved[name]);
  if (kept.current && values.every((value, i) => Object.is(value, kept.current?.values[i])))
    return kept.current.options;
  // A file without faces loads as a point cloud; whether the current mode can show it is the component's to say
  // (useModeCheck), so a change of mode needs no new load.
  const options = {
    ...Object.fromEntries(
      LOADER_OPTIONS.filter((name) => resolved[name] !== undefined).map((name) => [name, resolved[name]]),
    ),
    allowPoints: true,
  };
  kept.current = { values, options };
  return options;
}
