// The values of a model's own uniforms: how one is checked, and how it is written as numbers and read back from them
// (the `uniforms` attribute, `uniforms="toon.uBands=3 toon.uTint=1,0.5,0"`). Read by defineShadingModel, by the
// `uniforms` prop and by the uniform objects of the materials.
import type { OwnUniformScalar, OwnUniformType, OwnUniformValue, UniformDeclaration } from './ModelDefinition';

/** The number of components of each type. */
export const OWN_TYPE_SIZES: Readonly<Record<OwnUniformType, number>> = {
  float: 1,
  int: 1,
  bool: 1,
  vec2: 2,
  vec3: 3,
  vec4: 4,
};

/** A value as a sentence quotes it (models/ is read by props/, so props/describe.ts's helpers are not used here). */
export function quote(value: unknown): string {
  return typeof value === 'string' ? `"${value}"` : (JSON.stringify(value) ?? String(value));
}

/** A plain object (not an array, not null). */
export function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** The problem of one value of `type` (or null): a number, a whole number, a boolean or `n` finite numbers. */
export function scalarProblem(type: OwnUniformType, value: unknown): string | null {
  const size = OWN_TYPE_SIZES[type];
  const number = (x: unknown) => typeof x === 'number' && Number.isFinite(x);
  const ok =
    type === 'bool'
      ? typeof value === 'boolean'
      : size === 1
        ? number(value) && (type !== 'int' || Number.isInteger(value))
        : Array.isArray(value) && value.length === size && value.every(number);
  const takes =
    type === 'bool' ? 'true or false' : type === 'int' ? 'a whole number' : size === 1 ? 'a number' : `${size} numbers`;
  return ok ? null : `a${type === 'int' ? 'n' : ''} ${type} takes ${takes}, got ${quote(value)}`;
}

/** The problems of a value for `declaration` (its type, and its count for an array), each a sentence after `where`. */
export function valueProblems(declaration: UniformDeclaration, value: unknown, where: string): string[] {
  const { type, count } = declaration;
  if (count === undefined) {
    const problem = scalarProblem(type, value);
    return problem ? [`${where}: ${problem}`] : [];
  }
  if (!Array.isArray(value) || value.length !== count)
    return [`${where} must be a list of ${count} values (count is ${count}), got ${quote(value)}`];
  return value.flatMap((item, i) => {
    const problem = scalarProblem(type, item);
    return problem ? [`${where}[${i}]: ${problem}`] : [];
  });
}

/** A value as its numbers and booleans, in order (an array's items one after the other). */
export function valueNumbers(value: OwnUniformValue): (number | boolean)[] {
  return [value].flat(2) as (number | boolean)[];
}

/** The value of `declaration` that `numbers` give (as `valueNumbers` writes them), or undefined when their count is wrong. */
export function valueFromNumbers(
  declaration: UniformDeclaration,
  numbers: readonly number[],
): OwnUniformValue | undefined {
  const size = OWN_TYPE_SIZES[declaration.type];
  const count = declaration.count ?? 1;
  if (numbers.length !== size * count || !numbers.every(Number.isFinite)) return undefined;
  const item = (i: number): OwnUniformScalar =>
    declaration.type === 'bool'
      ? numbers[i] !== 0
      : size === 1
        ? (numbers[i] as number)
        : numbers.slice(i * size, (i + 1) * size);
  return declaration.count === undefined ? item(0) : Array.from({ length: count }, (_, i) => item(i));
}
