import { PROP_NAMES, PROP_TABLE, specOf, type PropName, type ResolvedProps, type TableProps } from './propTable';

/** Every attribute name of the table, kebab-case; URL parameters have the same names. */
export const ATTRIBUTE_NAMES: readonly string[] = PROP_NAMES.flatMap((name) => PROP_TABLE[name].attribute?.names ?? []);

/** The props that attributes give, and a sentence for each attribute that could not be read. */
export interface AttributeProps {
  props: TableProps;
  problems: string[];
}

/**
 * Reads the attributes (or URL parameters) as a page author writes them: `light="3,4,5"`, `models="flat,phong"`,
 * `controls="false"`, `shininess="20"`. A value that cannot be read is reported and left out, so the prop keeps its
 * default; values that read fine but are invalid (an unknown model, say) are left to the component, which says so in
 * the same box.
 */
export function attributesToProps(read: (name: string) => string | null | undefined): AttributeProps {
  const problems: string[] = [];
  const props: Record<string, unknown> = {};
  const get = (name: string) => {
    const value = read(name);
    return value === null || value === undefined ? undefined : value.trim();
  };
  for (const name of PROP_NAMES) {
    const value = specOf(name).attribute?.read(get, problems);
    if (value !== undefined) props[name] = value;
  }
  return { props: props as TableProps, problems };
}

/** The attributes that give back `resolved` (defaults are left out), in table order. */
export function propsToAttributes(resolved: Partial<ResolvedProps>): [name: string, text: string][] {
  const out: [string, string][] = [];
  for (const name of Object.keys(resolved) as PropName[]) {
    const codec = specOf(name).attribute;
    if (codec && resolved[name] !== undefined) out.push(...codec.write(resolved[name]));
  }
  return out;
}
