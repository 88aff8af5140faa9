// A small schema kit for the grading config: each key of an object is a field that knows its JSON Schema (for
// editors: dist/grading.schema.json) and its check (for the CLI and the lab), so the keys, the checks, the TypeScript
// type and the JSON Schema come from one description.
import type { Problem, ProblemKind } from '../core/Problem';
import { describe, isRecord } from '../props/describe';

/**
 * A mistake in a grading config, found where it is: a `Problem` (core/Problem.ts) of kind `config`, whose `name` is
 * where in the file (`scenes[0].hidden`) and `message` the sentence; a config has no stage or line.
 */
export type ConfigProblem = Pick<Problem, 'message'> & { kind: Extract<ProblemKind, 'config'>; name: string };

/** A JSON Schema (draft 2020-12) object. */
export type JsonSchema = { [key: string]: unknown };

/** What a check may need beyond the value: how a file named in the config becomes a path or a URL. */
export interface CheckContext {
  resolvePath(file: string): string;
}

/** One key of an object: its JSON Schema, its sentence, and its check. */
export interface Field<T> {
  /** What the key means: the JSON Schema's description, shown by editors. */
  description: string;
  /** The JSON Schema of its value, less the description. */
  json: JsonSchema;
  /** The object is refused without this key. */
  required?: boolean;
  /**
   * The value the config holds for `input` (undefined where the key is absent), or undefined after adding a problem
   * to `problems`; `where` is the key's place in the file, for sentences.
   */
  check(input: unknown, where: string, problems: ConfigProblem[], context: CheckContext): T | undefined;
}

/** Fields by key, in the order the keys are listed to a person. */
export type Fields = Record<string, Field<unknown>>;

/** The checked object of some fields: each key's checked value (absent where its check gave undefined). */
export type ValuesOf<F extends Fields> = {
  [K in keyof F as F[K] extends { required: true } ? K : never]: F[K] extends Field<infer T> ? T : never;
} & {
  [K in keyof F as F[K] extends { required: true } ? never : K]?: F[K] extends Field<infer T> ? T : never;
};

/** A problem at `where`: its sentence is `where` then `rest` (" must be …" or ": …"). */
export function problem(problems: ConfigProblem[], where: string, rest: string): undefined {
  problems.push({ kind: 'config', name: where, message: `${where}${rest}` });
  return undefined;
}

/** The keys of `input` that no field reads, as one problem. */
function unknownKeys(where: string, input: Record<string, unknown>, fields: Fields, problems: ConfigProblem[]): void {
  const known = Object.keys(fields);
  const extra = Object.keys(input).filter((key) => !known.includes(key));
  if (extra.length > 0)
    problem(problems, where, `: unknown key ${extra.map(describe).join(', ')}; the keys are ${known.join(', ')}`);
}

/**
 * Checks an object against its fields: unknown keys and each field, every problem added. The values, or undefined
 * when any problem was found in it. `where` is the object's place in the file; `path(key)` a key's.
 */
export function checkObject<F extends Fields>(
  fields: F,
  input: Record<string, unknown>,
  where: string,
  path: (key: string) => string,
  problems: ConfigProblem[],
  context: CheckContext,
): ValuesOf<F> | undefined {
  const before = problems.length;
  unknownKeys(where, input, fields, problems);
  const values: Record<string, unknown> = {};
  for (const [key, field] of Object.entries(fields)) {
    const value = field.check(input[key], path(key), problems, context);
    if (value !== undefined) values[key] = value;
  }
  return problems.length === before ? (values as ValuesOf<F>) : undefined;
}

/** The JSON Schema of an object of these fields: its keys, their descriptions, the required ones, no other key. */
export function objectSchema(fields: Fields, description?: string): JsonSchema {
  const properties = Object.fromEntries(
    Object.entries(fields).map(([key, field]) => [key, { description: field.description, ...field.json }]),
  );
  const required = Object.entries(fields)
    .filter(([, field]) => field.required)
    .map(([key]) => key);
  return {
    ...(description === undefined ? {} : { description }),
    type: 'object',
    properties,
    ...(required.length > 0 ? { required } : {}),
    additionalProperties: false,
  };
}

/** A record check for the fields of an object nested in the config (`tolerances`): refuses a non-object. */
export function nestedObject<F extends Fields>(
  fields: F,
  example: string,
): (input: unknown, where: string, problems: ConfigProblem[], context: CheckContext) => ValuesOf<F> | undefined {
  return (input, where, problems, context) => {
    if (input === undefined) return undefined;
    if (!isRecord(input))
      return problem(problems, where, ` must be an object such as ${example}, got ${describe(input)}`);
    return checkObject(fields, input, where, (key) => `${where}.${key}`, problems, context);
  };
}

/** A number check: finite and at least 0 (or above 0 with `positive`), with the sentence `must be …`. */
export function numberCheck(must: string, positive: boolean) {
  return (input: unknown, where: string, problems: ConfigProblem[]): number | undefined => {
    if (input === undefined) return undefined;
    if (typeof input === 'number' && Number.isFinite(input) && (positive ? input > 0 : input >= 0)) return input;
    return problem(problems, where, ` must be ${must}, got ${describe(input)}`);
  };
}
