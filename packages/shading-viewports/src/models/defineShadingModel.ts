import type {
  CustomShadingModel,
  ModelMistake,
  ModelReference,
  OwnUniformType,
  ShadingModelDefinition,
  UniformDeclaration,
} from './ModelDefinition';
import { addCustomModel } from './customModels';
import { OWN_TYPE_SIZES, valueProblems } from './ownUniforms';
import { isBuiltInModel } from './shadingModels';

// models/ is read by props/, so these two small helpers are written here rather than imported from props/describe.ts.
function describe(value: unknown): string {
  return typeof value === 'string' ? `"${value}"` : (JSON.stringify(value) ?? String(value));
}
function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

const TYPE_LIST = 'float, int, bool, vec2, vec3 or vec4';
// three writes these into every program itself; a model's own uniform of one of these names could never be set.
const THREE_NAMES = [
  'modelMatrix',
  'modelViewMatrix',
  'projectionMatrix',
  'viewMatrix',
  'normalMatrix',
  'cameraPosition',
  'isOrthographic',
];

function checkUniform(where: string, input: unknown, seen: Set<string>, problems: string[]): void {
  if (!isRecord(input)) {
    problems.push(`${where} must be { name, type, value, … }, got ${describe(input)}`);
    return;
  }
  const { name, type, value, count } = input;
  if (typeof name !== 'string' || !/^[A-Za-z_]\w*$/.test(name) || name.startsWith('gl_'))
    problems.push(`${where}.name must be a GLSL name such as "uBands", got ${describe(name)}`);
  else if (seen.has(name)) problems.push(`${where}: the uniform "${name}" is declared twice`);
  else if (THREE_NAMES.includes(name))
    problems.push(`${where}: three writes "${name}" itself; name the uniform otherwise`);
  else seen.add(name);
  if (typeof type !== 'string' || !Object.prototype.hasOwnProperty.call(OWN_TYPE_SIZES, type)) {
    problems.push(`${where}.type is ${describe(type)}; use ${TYPE_LIST}`);
    return;
  }
  const t = type as OwnUniformType;
  if (count !== undefined && !(typeof count === 'number' && Number.isInteger(count) && count >= 1))
    problems.push(`${where}.count must be a whole number of at least 1, got ${describe(count)}`);
  else
    problems.push(
      ...valueProblems({ name: '', type: t, value: 0, ...(count !== undefined && { count }) }, value, `${where}.value`),
    );
  for (const key of ['min', 'max', 'step'] as const)
    if (input[key] !== undefined && !(typeof input[key] === 'number' && Number.isFinite(input[key])))
      problems.push(`${where}.${key} must be a number, got ${describe(input[key])}`);
  if (typeof input.min === 'number' && typeof input.max === 'number' && !(input.min < input.max))
    problems.push(`${where}: min (${input.min}) must be less than max (${input.max})`);
  if (input.color !== undefined && input.color !== false && t !== 'vec3')
    problems.push(`${where}.color is only for a vec3, and this uniform is a ${t}`);
  if (input.label !== undefined && typeof input.label !== 'string')
    problems.push(`${where}.label must be a string, got ${describe(input.label)}`);
}

function checkReference(where: string, input: unknown, problems: string[]): void {
  if (!isRecord(input) || typeof input.vertex !== 'function' || typeof input.fragment !== 'function')
    problems.push(`${where} must be { vertex(positionEye, normalEye, u), fragment(varyings, faceNormal, u) }`);
}

function freezeUniform(u: UniformDeclaration): Readonly<UniformDeclaration> {
  const value = Array.isArray(u.value)
    ? Object.freeze(u.value.map((x) => (Array.isArray(x) ? Object.freeze([...x]) : x)))
    : u.value;
  return Object.freeze({ ...u, value });
}

/**
 * Makes a shading model of a course's own GLSL, uniforms and reference, usable wherever a built-in model's name is:
 * `models={['flat', toon]}` in the component (which registers it), or by its name once `registerShadingModel` ran.
 * Throws one error listing every problem of the declaration.
 */
export function defineShadingModel<Own extends object = Record<never, never>>(
  definition: ShadingModelDefinition<Own>,
): CustomShadingModel<Own> {
  const input: unknown = definition;
  if (!isRecord(input))
    throw new TypeError(
      `shading-viewports: defineShadingModel takes { name, label, vertexShader, fragmentShader, … }, got ${describe(input)}`,
    );
  const problems: string[] = [];
  const { name } = input;
  if (typeof name !== 'string' || !/^[a-z][a-z0-9-]*$/.test(name))
    problems.push(
      `name must be lower case letters, digits and "-", starting with a letter (such as "toon"), got ${describe(name)}`,
    );
  else if (isBuiltInModel(name)) problems.push(`name "${name}" is a built-in shading model's; choose another name`);
  if (typeof input.label !== 'string' || input.label.trim() === '')
    problems.push(`label must be a non-empty string, got ${describe(input.label)}`);
  for (const key of ['vertexShader', 'fragmentShader'])
    if (typeof input[key] !== 'string' || (input[key] as string).trim() === '')
      problems.push(`${key} must be a non-empty string of GLSL, got ${describe(input[key])}`);
  if (input.bindings !== undefined && !isRecord(input.bindings))
    problems.push(`bindings must be { attributes?, uniforms? }, got ${describe(input.bindings)}`);
  const seen = new Set<string>();
  if (input.uniforms !== undefined && !Array.isArray(input.uniforms))
    problems.push(`uniforms must be a list of { name, type, value, … }, got ${describe(input.uniforms)}`);
  else (input.uniforms ?? []).forEach((u: unknown, i: number) => checkUniform(`uniforms[${i}]`, u, seen, problems));
  if (input.reference !== undefined) checkReference('reference', input.reference, problems);
  if (input.mistakes !== undefined && !Array.isArray(input.mistakes))
    problems.push(`mistakes must be a list of { id, description, reference }`);
  else
    (input.mistakes ?? []).forEach((m: unknown, i: number) => {
      const where = `mistakes[${i}]`;
      if (!isRecord(m) || typeof m.id !== 'string' || m.id === '' || typeof m.description !== 'string')
        problems.push(`${where} must be { id, description, reference } with an id and a sentence`);
      else checkReference(`${where}.reference`, m.reference, problems);
    });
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
      `shading-viewports: registerShadingModel takes a model made by defineShadingModel, got ${describe(model)}`,
    );
  addCustomModel(model);
}
