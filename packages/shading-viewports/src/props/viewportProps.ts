import { DEFAULT_MODELS, SHADING_MODELS, isShadingModel, type ShadingModel } from '../models/shadingModels';
import { MODEL_LIST, describe, isRecord, sameData } from './describe';
import { addCustomModel } from '../models/customModels';
import type { AnyCustomShadingModel } from '../models/ModelDefinition';
import { numberText, readNumbers } from './propKinds';
import type { PropSpec } from './PropSpec';

/** A rotation as a unit quaternion `[x, y, z, w]`. */
export type Quaternion4 = readonly [number, number, number, number];

/** The `rotation` prop: one quaternion for every viewport, or one per shading model. */
export type RotationInput = Quaternion4 | Partial<Record<ShadingModel, Quaternion4>>;

/** Each model's rotation, resolved. */
export type RotationState = Readonly<Record<ShadingModel, Quaternion4>>;

const IDENTITY: Quaternion4 = [0, 0, 0, 1];

/** A model made by `defineShadingModel` given in `models` is registered, and its name used from then on. */
function modelName(entry: unknown, problems: string[]): unknown {
  if (!isRecord(entry) || entry.kind !== 'shading-model') return entry;
  try {
    addCustomModel(entry as unknown as AnyCustomShadingModel);
  } catch (error) {
    problems.push(`models: ${(error as Error).message}`);
  }
  return entry.name;
}

/**
 * `models`: one viewport per entry, left to right, a built-in model's name or a model made by `defineShadingModel`;
 * unknown names are left out (all unknown: the default).
 */
export const modelsProp: PropSpec<readonly (ShadingModel | AnyCustomShadingModel)[], readonly ShadingModel[]> = {
  default: DEFAULT_MODELS,
  resolve(given, problems) {
    if (!Array.isArray(given) || given.length === 0) {
      problems.push(`models must be a non-empty array of ${SHADING_MODELS.join(', ')}, got ${describe(given)}`);
      return DEFAULT_MODELS;
    }
    const input = given.map((entry) => modelName(entry, problems));
    const unknown = input.filter((m) => !isShadingModel(m));
    if (unknown.length > 0)
      problems.push(`models: unknown shading model ${unknown.map(describe).join(', ')}; use ${MODEL_LIST}`);
    const known = input.filter(isShadingModel);
    return known.length > 0 ? known : DEFAULT_MODELS;
  },
  equal: sameData,
  attribute: {
    names: ['models'],
    read: (get) =>
      get('models')
        ?.split(/[\s,]+/)
        .filter(Boolean) as ShadingModel[] | undefined,
    write: (models) => (sameData(models, DEFAULT_MODELS) ? [] : [['models', models.join(',')]]),
  },
};

function readQuaternion(value: unknown, where: string, problems: string[]): Quaternion4 | undefined {
  const ok =
    Array.isArray(value) && value.length === 4 && value.every((x) => typeof x === 'number' && Number.isFinite(x));
  const length = ok ? Math.hypot(...(value as number[])) : 0;
  if (!ok || !(length > 0)) {
    problems.push(
      `${where} must be a quaternion [x, y, z, w] of four finite numbers, not all zero, got ${describe(value)}`,
    );
    return undefined;
  }
  return (value as number[]).map((x) => x / length) as unknown as Quaternion4;
}

function everyModel(rotation: Quaternion4): RotationState {
  return Object.fromEntries(SHADING_MODELS.map((model) => [model, rotation])) as RotationState;
}

function quaternionText(q: Quaternion4): string {
  return q.map(numberText).join(',');
}

/**
 * `rotation`: the viewports' starting rotation (a drag turns them from there), one quaternion for all or one per model.
 * As an attribute: `rotation="x,y,z,w"`, or per model `rotation="flat:x,y,z,w phong:x,y,z,w"`.
 */
export const rotationProp: PropSpec<RotationInput, RotationState> = {
  default: everyModel(IDENTITY),
  resolve(input, problems) {
    if (Array.isArray(input)) return everyModel(readQuaternion(input, 'rotation', problems) ?? IDENTITY);
    if (!isRecord(input)) {
      problems.push(
        `rotation must be a quaternion [x, y, z, w] or { ${SHADING_MODELS.map((m) => `'${m}'?`).join(', ')} } of them, got ${describe(input)}`,
      );
      return everyModel(IDENTITY);
    }
    const rotation: Record<ShadingModel, Quaternion4> = { ...everyModel(IDENTITY) };
    for (const [model, q] of Object.entries(input)) {
      if (q === undefined) continue;
      if (!isShadingModel(model))
        problems.push(`rotation: unknown shading model ${describe(model)}; use ${MODEL_LIST}`);
      else rotation[model] = readQuaternion(q, `rotation.${model}`, problems) ?? IDENTITY;
    }
    return rotation;
  },
  equal: sameData,
  attribute: {
    names: ['rotation'],
    read(get, problems) {
      const text = get('rotation');
      if (text === undefined) return undefined;
      if (!text.includes(':'))
        return readNumbers(get, 'rotation', 4, '0,0.38,0,0.92', problems) as unknown as Quaternion4 | undefined;
      const input: Record<string, unknown> = {};
      for (const group of text.split(/\s+/).filter(Boolean)) {
        const [model = '', numbers = ''] = group.split(':');
        input[model] = readNumbers(() => numbers, `rotation (${model})`, 4, '0,0.38,0,0.92', problems);
      }
      return input as RotationInput;
    },
    write(rotation) {
      const [first, ...rest] = SHADING_MODELS.map((model) => rotation[model]);
      if (rest.every((q) => sameData(q, first)))
        return sameData(first, IDENTITY) ? [] : [['rotation', quaternionText(first as Quaternion4)]];
      // The default viewports always, another model only when it is turned: a link stays as short as the figure needs.
      const written = SHADING_MODELS.filter(
        (model) => DEFAULT_MODELS.includes(model) || !sameData(rotation[model], IDENTITY),
      );
      return [
        ['rotation', written.map((model) => `${model}:${quaternionText(rotation[model] ?? IDENTITY)}`).join(' ')],
      ];
    },
  },
};
