import { PROP_NAMES, specOf, type PropName, type ResolvedProps } from './propTable';

/** The props as they come: any value, any type (from JavaScript, an attribute or a URL parameter). */
export type RawProps = { [K in PropName]?: unknown };

/**
 * Checks the props and turns them into the values the viewports use. Every problem is reported as a sentence that
 * says what to write instead; the offending prop falls back to its default so the pictures stay up.
 */
export function resolveProps(props: RawProps): { resolved: ResolvedProps; errors: string[] } {
  const errors: string[] = [];
  const resolved: Record<string, unknown> = {};
  for (const name of PROP_NAMES) {
    const spec = specOf(name);
    const input = props[name];
    resolved[name] = input === undefined ? spec.default : spec.resolve(input, errors);
  }
  return { resolved: resolved as ResolvedProps, errors };
}

export type { NormalMatrixMode, ResolvedProps } from './propTable';
export type { LightInput } from './lightProp';
export type { MaterialInput } from './materialProp';
