// The `uniforms` prop: values of the own uniforms of models made by defineShadingModel, by model and GLSL name. Each
// is checked against the model's declaration (its type, its count), as the model's entry says, and the store holds
// only what is given: a uniform not given has its declared value (models/customReference.ts, store/modelUniforms.ts).
import type { OwnUniformValue } from '../models/ModelDefinition';
import { valueFromNumbers, valueNumbers, valueProblems } from '../models/ownUniforms';
import { customModel } from '../models/shadingModels';
import { describe, isRecord, sameData } from './describe';
import type { PropSpec } from './PropSpec';

/** Own uniform values by model and GLSL name, e.g. `{ toon: { uBands: 3 } }`. */
export type ModelUniforms = Readonly<Record<string, Readonly<Record<string, OwnUniformValue>>>>;

const EXAMPLE = '{ toon: { uBands: 3 } }';

function resolveModelUniforms(input: unknown, problems: string[]): ModelUniforms {
  if (!isRecord(input)) {
    problems.push(`uniforms must be an object such as ${EXAMPLE}, got ${describe(input)}`);
    return {};
  }
  const resolved: Record<string, Record<string, OwnUniformValue>> = {};
  for (const [name, values] of Object.entries(input)) {
    if (values === undefined) continue;
    const model = customModel(name);
    if (!model || !isRecord(values)) {
      problems.push(
        `uniforms.${name} must be { uniform: value } of a model made by defineShadingModel and used or registered on this page`,
      );
      continue;
    }
    const own: Record<string, OwnUniformValue> = {};
    for (const [uniform, value] of Object.entries(values)) {
      if (value === undefined) continue;
      const declaration = model.uniforms.find((u) => u.name === uniform);
      if (!declaration) {
        const names = model.uniforms.map((u) => u.name).join(', ') || 'none';
        problems.push(`uniforms.${name}.${uniform}: ${model.label} declares no such uniform (it has ${names})`);
        continue;
      }
      const found = valueProblems(declaration, value, `uniforms.${name}.${uniform}`);
      if (found.length > 0) problems.push(...found);
      else own[uniform] = value as OwnUniformValue;
    }
    if (Object.keys(own).length > 0) resolved[name] = own;
  }
  return resolved;
}

/** `uniforms="toon.uBands=3 toon.uTint=1,0.5,0"`: each entry model.name=numbers (a bool as true/false or 1/0). */
function readAttribute(text: string, problems: string[]): Record<string, Record<string, OwnUniformValue>> {
  const input: Record<string, Record<string, OwnUniformValue>> = {};
  for (const entry of text.split(/\s+/).filter(Boolean)) {
    const [, model = '', name, numbers = ''] = /^([^.=]+)\.([^=]+)=(.+)$/.exec(entry) ?? [];
    const declaration = customModel(model)?.uniforms.find((u) => u.name === name);
    const value =
      declaration &&
      valueFromNumbers(
        declaration,
        numbers.split(',').map((x) => (x === 'true' ? 1 : x === 'false' ? 0 : Number(x || NaN))),
      );
    if (declaration && value !== undefined) (input[model] ??= {})[declaration.name] = value;
    else
      problems.push(
        `uniforms="${text}": "${entry}" is not model.uniform=value of a registered model's uniform, such as "toon.uBands=3"`,
      );
  }
  return input;
}

/** The `uniforms` prop's entry. */
export const modelUniformsProp: PropSpec<ModelUniforms, ModelUniforms> = {
  default: {},
  resolve: resolveModelUniforms,
  equal: sameData,
  attribute: {
    names: ['uniforms'],
    read: (get, problems) => {
      const text = get('uniforms');
      return text === undefined ? undefined : readAttribute(text, problems);
    },
    write: (uniforms) => {
      const entries = Object.entries(uniforms).flatMap(([model, values]) =>
        Object.entries(values).map(([name, value]) => `${model}.${name}=${valueNumbers(value).join(',')}`),
      );
      return entries.length === 0 ? [] : [['uniforms', entries.join(' ')]];
    },
  },
};
