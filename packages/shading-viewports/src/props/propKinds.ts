import { parseColor, toHex } from '../core/parseColor';
import type { Rgb } from '../core/materialPresets';
import { describe, isVector3 } from './describe';
import { type AttributeCodec, type AttributeRead, type PanelInput, type PropSpec, type UniformSpec } from './PropSpec';

/** Three numbers, as the props take them. */
export type Triple = readonly [number, number, number];

/** Reads one attribute as a number; text that is not one is a problem. */
export function readNumber(get: AttributeRead, name: string, problems: string[]): number | undefined {
  const text = get(name);
  if (text === undefined) return undefined;
  const value = text === '' ? Number.NaN : Number(text);
  if (Number.isFinite(value)) return value;
  problems.push(`${name}="${text}" is not a number`);
  return undefined;
}

const COUNT_WORDS: Record<number, string> = { 3: 'three', 4: 'four' };

/** Reads `count` numbers separated by commas or spaces (`"3,4,5"`). */
export function readNumbers(
  get: AttributeRead,
  name: string,
  count: number,
  example: string,
  problems: string[],
): number[] | undefined {
  const text = get(name);
  if (text === undefined) return undefined;
  const parts = text
    .split(/[\s,]+/)
    .filter(Boolean)
    .map(Number);
  if (parts.length === count && parts.every(Number.isFinite)) return parts;
  problems.push(`${name}="${text}" must be ${COUNT_WORDS[count] ?? count} numbers such as "${example}"`);
  return undefined;
}

/** A number as an attribute writes it: the shortest text that reads back as the same number. */
export function numberText(value: number): string {
  return String(value);
}

/** A text attribute taken as it is written (trimmed). */
function textCodec<T extends string>(name: string, isDefault: (value: T) => boolean): AttributeCodec<T, T> {
  return {
    names: [name],
    read: (get) => get(name) as T | undefined,
    write: (value) => (isDefault(value) ? [] : [[name, value]]),
  };
}

interface NumberPropOptions {
  default: number;
  attribute: string;
  /** The check, and the sentence after "must be", e.g. "a positive number of pixels". */
  valid: (value: number) => boolean;
  must: string;
  propName: string;
  panel?: Omit<PanelInput<number>, 'read' | 'write'>;
  /** The uniform the number is written to, as it is (its panel input, if any, moves it). */
  uniform?: Omit<UniformSpec<number>, 'value' | 'inputs'>;
}

/** A finite number with a range check; optionally one slider. */
export function numberProp(options: NumberPropOptions): PropSpec<number, number> {
  return {
    default: options.default,
    resolve(input, problems) {
      if (typeof input === 'number' && Number.isFinite(input) && options.valid(input)) return input;
      problems.push(`${options.propName} must be ${options.must}, got ${describe(input)}`);
      return options.default;
    },
    attribute: {
      names: [options.attribute],
      read: (get, problems) => readNumber(get, options.attribute, problems),
      write: (value) => (value === options.default ? [] : [[options.attribute, numberText(value)]]),
    },
    ...(options.panel && {
      panel: [
        {
          ...options.panel,
          read: (value) => value,
          write: (_value, input) => (options.valid(input as number) ? (input as number) : undefined),
        },
      ],
    }),
    ...(options.uniform && {
      uniforms: [
        { ...options.uniform, value: (value: number) => value, inputs: options.panel ? [options.panel.key] : [] },
      ],
    }),
  };
}

/** true or false. As an attribute: present means true, unless written "false". */
export function flagProp(options: {
  default: boolean;
  attribute: string;
  propName: string;
  panelLabel?: string;
}): PropSpec<boolean, boolean> {
  const { attribute } = options;
  return {
    default: options.default,
    resolve(input, problems) {
      if (typeof input === 'boolean') return input;
      problems.push(`${options.propName} must be true or false, got ${describe(input)}`);
      return options.default;
    },
    attribute: {
      names: [attribute],
      read: (get) => {
        const text = get(attribute);
        return text === undefined ? undefined : text.toLowerCase() !== 'false';
      },
      write: (value) => (value === options.default ? [] : [[attribute, String(value)]]),
    },
    ...(options.panelLabel && {
      panel: [
        {
          key: options.propName,
          label: options.panelLabel,
          read: (value) => value,
          write: (_value, input) => Boolean(input),
        },
      ],
    }),
  };
}

/** One of a list of names; optionally a select. */
export function enumProp<T extends string>(options: {
  values: readonly T[];
  default: T;
  attribute: string;
  propName: string;
  panelLabel?: string;
}): PropSpec<T, T> {
  const { values, propName } = options;
  const isValue = (input: unknown): input is T => (values as readonly unknown[]).includes(input);
  return {
    default: options.default,
    resolve(input, problems) {
      if (isValue(input)) return input;
      problems.push(`${propName} must be one of ${values.map((v) => `'${v}'`).join(', ')}, got ${describe(input)}`);
      return options.default;
    },
    attribute: textCodec<T>(options.attribute, (value) => value === options.default),
    ...(options.panelLabel && {
      panel: [
        {
          key: propName,
          label: options.panelLabel,
          settings: { options: values },
          read: (value) => value,
          write: (_value, input) => (isValue(input) ? input : undefined),
        },
      ],
    }),
  };
}

/** A CSS colour (or an RGB triple in [0, 1]), resolved to an RGB triple. */
export function colorProp(options: { default: string; attribute: string; propName: string }): PropSpec<string, Rgb> {
  const fallback = parseColor(options.default) as Rgb;
  return {
    default: fallback,
    resolve(input, problems) {
      const colour = parseColor(input);
      if (colour) return colour;
      problems.push(`${options.propName} must be a CSS colour such as '${options.default}', got ${describe(input)}`);
      return fallback;
    },
    equal: (a, b) => toHex(a) === toHex(b),
    attribute: {
      names: [options.attribute],
      read: (get) => get(options.attribute),
      write: (value) => (toHex(value) === toHex(fallback) ? [] : [[options.attribute, toHex(value)]]),
    },
  };
}

/** Whether two triples hold the same numbers. */
export function sameTriple(a: Triple, b: Triple): boolean {
  return a[0] === b[0] && a[1] === b[1] && a[2] === b[2];
}

/** Three finite numbers passing `valid`; optionally one slider per axis (`x`, `y`, `z` after the label). */
export function tripleProp(options: {
  default: Triple;
  attribute: string;
  example: string;
  propName: string;
  valid: (value: Triple) => boolean;
  must: string;
  panel?: { key: string; label: string; min: number; max: number; step: number };
}): PropSpec<Triple, Triple> {
  const { panel } = options;
  return {
    default: options.default,
    resolve(input, problems) {
      if (isVector3(input) && options.valid(input)) return [input[0], input[1], input[2]];
      problems.push(`${options.propName} must be ${options.must}, got ${describe(input)}`);
      return options.default;
    },
    equal: sameTriple,
    attribute: {
      names: [options.attribute],
      read: (get, problems) => readNumbers(get, options.attribute, 3, options.example, problems) as Triple | undefined,
      write: (value) =>
        sameTriple(value, options.default) ? [] : [[options.attribute, value.map(numberText).join(',')]],
    },
    ...(panel && {
      panel: axisInputs(
        panel,
        (value) => value,
        (_value, next) => (options.valid(next) ? next : undefined),
      ),
    }),
  };
}

/**
 * One slider per axis of a triple inside a prop's value: `get` finds the triple, `set` puts a new one back (or refuses
 * it with undefined).
 */
export function axisInputs<Value>(
  panel: { key: string; label: string; min: number; max: number; step: number },
  get: (value: Value) => Triple,
  set: (value: Value, triple: Triple) => Value | undefined,
): PanelInput<Value>[] {
  return (['x', 'y', 'z'] as const).map((axis, i) => ({
    key: `${panel.key}${axis.toUpperCase()}`,
    label: `${panel.label} ${axis}`,
    settings: { min: panel.min, max: panel.max, step: panel.step },
    read: (value: Value) => get(value)[i] as number,
    write: (value: Value, input: number | string | boolean) => {
      const next = [...get(value)] as [number, number, number];
      next[i] = input as number;
      return set(value, next);
    },
  }));
}
