import type {
  CustomShadingModel,
  ModelMistake,
  ModelReference,
  ShadingModelDefinition,
  UniformDeclaration,
} from './ModelDefinition';
import { addCustomModel } from './customModels';
import { OWN_TYPE_SIZES, isRecord, quote, valueProblems } from './ownUniforms';
import { isBuiltInModel } from './shadingModels';

const REFERENCE = '{ vertex(positionEye, normalEye, u), fragment(varyings, faceNormal, u) }';
const isNumber = (x: unknown) => typeof x === 'number' && Number.isFinite(x);

/** Says `${where} must be ${what}, got …` unless `ok`. */
type Need = (ok: unknown, where: string, what: string, value: unknown) => void;

function checkUniform(where: string, input: unknown, seen: Set<unknown>, need: Need, problems: string[]): void {
  if (!isRecord(input)) return need(false, where, '{ name, type, value, … }', input);
  const { name, type, count, min, max } = input;
  const glslName = typeof name === 'string' && /^[A-Za-z_]\w*$/.test(name) && !name.startsWith('gl_');
  need(glslName, `${where}.name`, 'a GLSL name such as "uBands"', name);
  if (glslName && seen.has(name)) problems.push(`${where}: the uniform "${name}" is declared twice`);
  seen.add(name);
  if (typeof type !== 'string' || !Object.prototype.hasOwnProperty.call(OWN_TYPE_SIZES, type))
    return void problems.push(`${where}.type is ${quote(type)}; use float, int, bool, vec2, vec3 or vec4`);
  const whole = count === undefined || (Number.isInteger(count) && (count as number) >= 1);
  need(whole, `${where}.count`, 'a whole number of at least 1', count);
  if (whole) problems.push(...valueProblems(input as unknown as UniformDeclaration, input.value, `${where}.value`));
  for (const key of ['min', 'max', 'step'])
    need(input[key] === undefined || isNumber(input[key]), `${where}.${key}`, 'a number', input[key]);
  if (isNumber(min) && isNumber(max) && !((min as number) < (max as number)))
    problems.push(`${where}: min (${min}) must be less than max (${max})`);
  if (input.color && type !== 'vec3') problems.push(`${where}.color is only for a vec3, and this uniform is a ${type}`);
  need(input.label === undefined || typeof input.label === 'string', `${where}.label`, 'a string', input.label);
}

const isReference = (x: unknown) => isRecord(x) && typeof x.vertex === 'function' && typeof x.fragment === 'function';

function freezeUniform(u: UniformDeclaration): Readonly<UniformDeclaration> {
  const freeze = <T>(x: T): T => (Array.isArray(x) ? (Object.freeze(x.map(freeze)) as T) : x);
  return Object.freeze({ ...u, value: freeze(u.value) });
}

/**
 * Makes a shading model of a course's own GLSL, uniforms and reference, usable wherever a built-in model's name is:
 * `models={['flat', toon]}` in the component (which registers it), or by its name once `registerShadingModel` ran.
 * Throws one error listing every problem of the declaration.
 */
export function defineShadingModel<Own extends object = Record<never, never>>(
  definition: ShadingModelDefinition<Own>,
): CustomShadingModel<Own> {
  // Not an object: every field is reported missing.
  const input: Record<string, unknown> = isRecord(definition) ? definition : {};
  const problems: string[] = [];
  const need: Need = (ok, where, what, value) =>
    void (ok || problems.push(`${where} must be ${what}, got ${quote(value)}`));
  const { name, uniforms = [], mistakes = [] } = input;
  const text = (x: unknown) => typeof x === 'string' && x.trim() !== '';
  need(
    typeof name === 'string' && /^[a-z][a-z0-9-]*$/.test(name),
    'name',
    'lower case letters, digits and "-" (such as "toon")',
    name,
  );
  if (isBuiltInModel(name)) problems.push(`name "${name}" is a built-in shading model's; choose another name`);
  need(text(input.label), 'label', 'a non-empty string', input.label);
  for (const key of ['vertexShader', 'fragmentShader'])
    need(text(input[key]), key, 'a non-empty string of GLSL', input[key]);
  need(
    input.bindings === undefined || isRecord(input.bindings),
    'bindings',
    '{ attributes?, uniforms? }',
    input.bindings,
  );
  const seen = new Set();
  need(Array.isArray(uniforms), 'uniforms', 'a list of { name, type, value, … }', uniforms);
  if (Array.isArray(uniforms)) uniforms.forEach((u, i) => checkUniform(`uniforms[${i}]`, u, seen, need, problems));
  need(input.reference === undefined || isReference(input.reference), 'reference', REFERENCE, '…');
  need(Array.isArray(mistakes), 'mistakes', 'a list of { id, description, reference }', mistakes);
  if (Array.isArray(mistakes))
    mistakes.forEach((m, i) =>
      need(
        isRecord(m) && text(m.id) && typeof m.description === 'string' && isReference(m.reference),
        `mistakes[${i}]`,
        `{ id, description, reference: ${REFERENCE} }`,
        '…',
      ),
    );
  if (problems.length > 0) {
    const who = typeof name === 'string' ? ` "${name}"` : '';
    throw new TypeError(`shading-viewports: defineShadingModel${who}: ${problems.join('; ')}`);
  }
  const model: CustomShadingModel<Own> = {
    ...definition,
    kind: 'shading-model',
    uniforms: Object.freeze((definition.uniforms ?? []).map(freezeUniform)),
    mistakes: Object.freeze([...(definition.mistakes ?? [])]) as readonly ModelMistake<Own>[],
    ...(definition.reference && { reference: Object.freeze({ ...definition.reference }) as ModelReference<Own> }),
  };
  return Object.freeze(model);
}

/**
 * Makes `model`'s name usable in the element's `models` attribute, its properties and the URL parameters of this page.
 * Registering it again does nothing; another model of the same name throws.
 */
export function registerShadingModel(model: CustomShadingModel<object>): void {
  if (!isRecord(model) || model.kind !== 'shading-model')
    throw new TypeError(
      `shading-viewports: registerShadingModel takes a model made by defineShadingModel, got ${quote(model)}`,
    );
  addCustomModel(model);
}
