import { DRAW_UNIFORM_TYPES } from './bindingVocabulary';
import type { PropSpec, UniformType } from './PropSpec';

/** One uniform of the shaders, as the prop table declares it: the rows of the README's table of uniforms. */
export interface UniformRow {
  /** The GLSL name, `u` + camelCase. */
  name: string;
  type: UniformType;
  /** Its value for the prop's default. */
  default: number | readonly [number, number, number];
  /** The panel inputs that move it, by their labels. */
  control: string;
  meaning: string;
  /** The prop whose value it holds. */
  prop: string;
  /** The name a student program's `bindings` use for it: the uniform's name without its `u`. */
  binding: string;
  /** Its eye-space twin for `bindings`, if it is a position. */
  eyeBinding?: string;
  /** A size in pixels, scaled with the drawing's resolution. */
  inPixels: boolean;
  /** Its value for a resolved value of the prop. */
  value(propValue: unknown): number | readonly [number, number, number];
}

/** The uniform rows of a prop table, in table order. */
export function uniformRows(table: Readonly<Record<string, PropSpec<unknown, unknown>>>): UniformRow[] {
  return Object.entries(table).flatMap(([prop, spec]) =>
    (spec.uniforms ?? []).map((uniform): UniformRow => {
      const labels = uniform.inputs.map((key) => spec.panel?.find((input) => input.key === key)?.label ?? key);
      return {
        name: uniform.name,
        type: uniform.type,
        default: uniform.value(spec.default),
        control: labels.join(', '),
        meaning: uniform.meaning,
        prop,
        binding: uniform.name.charAt(1).toLowerCase() + uniform.name.slice(2),
        ...(uniform.eyeBinding !== undefined && { eyeBinding: uniform.eyeBinding }),
        inPixels: uniform.inPixels ?? false,
        value: uniform.value,
      };
    }),
  );
}

/**
 * The GLSL types each uniform source of `bindings` can be written as: the draw's own values, then each row's binding
 * (and eye-space twin). A `vec3` may also be bound as a `vec4` (a position gets w = 1, a colour a = 1).
 */
export function uniformTypes(rows: readonly UniformRow[]): Readonly<Record<string, readonly string[]>> {
  const types: Record<string, readonly string[]> = { ...DRAW_UNIFORM_TYPES };
  for (const row of rows) {
    const written = row.type === 'vec3' ? ['vec3', 'vec4'] : [row.type];
    types[row.binding] = written;
    if (row.eyeBinding) types[row.eyeBinding] = written;
  }
  return types;
}
