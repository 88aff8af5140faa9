import { useControls } from 'leva';
import { useLayoutEffect, type ReactNode } from 'react';
import type { OwnUniformScalar, OwnUniformValue, UniformDeclaration } from '../models/ModelDefinition';
import { customModel, type ShadingModel } from '../models/shadingModels';
import type { ShadingState, ShadingStore } from '../store/createShadingStore';
import type { LevaStore } from './useBoundControls';

type Schema = Exclude<Parameters<typeof useControls>[0], string | (() => unknown)>;
type Shown = number | boolean | string | Record<string, number>;

const AXES = ['x', 'y', 'z', 'w'];
const NONE: readonly UniformDeclaration[] = [];
const hex = (c: readonly number[]) =>
  `#${c
    .map((x) =>
      Math.round(Math.min(1, Math.max(0, x)) * 255)
        .toString(16)
        .padStart(2, '0'),
    )
    .join('')}`;

/** What leva shows for one value: a number, a checkbox, a colour as #rrggbb, or a vector as { x, y, z, w }. */
function shown(declaration: UniformDeclaration, value: OwnUniformScalar): Shown {
  if (typeof value !== 'object') return value;
  if (declaration.color) return hex(value);
  return Object.fromEntries(value.map((x, i) => [AXES[i] as string, x]));
}

/** The value of a uniform back from what leva reports. */
function fromShown(declaration: UniformDeclaration, input: unknown): OwnUniformScalar {
  if (typeof input === 'number' || typeof input === 'boolean') return input;
  if (typeof input === 'string') {
    const n = Number.parseInt(input.slice(1, 7), 16);
    return [(n >> 16) & 255, (n >> 8) & 255, n & 255].map((x) => x / 255);
  }
  return AXES.slice(0, declaration.type === 'vec2' ? 2 : declaration.type === 'vec3' ? 3 : 4).map((axis) =>
    Number((input as Record<string, number>)[axis]),
  );
}

/** Each item of a uniform: the whole value, or for an array (`count`) each of its items, with its key and label. */
function items(model: ShadingModel, declaration: UniformDeclaration, suffix: string) {
  const label = declaration.label ?? declaration.name;
  if (declaration.count === undefined) return [{ key: `${model}_${declaration.name}${suffix}`, label, index: -1 }];
  return Array.from({ length: declaration.count }, (_, i) => ({
    key: `${model}_${declaration.name}_${i}${suffix}`,
    label: `${label} ${i + 1}`,
    index: i,
  }));
}

function valueOf(state: ShadingState, model: ShadingModel, declaration: UniformDeclaration): OwnUniformValue {
  return state.uniforms[model]?.[declaration.name] ?? declaration.value;
}

function itemOf(value: OwnUniformValue, index: number): OwnUniformScalar {
  return index < 0 ? (value as OwnUniformScalar) : ((value as readonly OwnUniformScalar[])[index] as OwnUniformScalar);
}

/**
 * The controls of the own uniforms of one model made by `defineShadingModel`, in `levaStore` (its folder's): an input
 * per uniform (per item of an array) from its declaration: a slider in its range, a checkbox, a colour picker, a
 * vector. Moving one writes the `uniforms` state of the store, which writes the uniform and draws once (leva's
 * transient `onChange`: no React render); a change of the prop moves the input. `labelOf` gives an input's label.
 */
export function useModelUniformControls(
  store: ShadingStore,
  levaStore: LevaStore,
  model: ShadingModel,
  suffix: string,
  labelOf: (label: string) => ReactNode = (label) => label,
) {
  const uniforms = customModel(model)?.uniforms ?? NONE;
  const [, set] = useControls(
    (): Schema => {
      const state = store.getState();
      const schema: Schema = {};
      for (const declaration of uniforms)
        for (const item of items(model, declaration, suffix)) {
          const int = declaration.type === 'int';
          schema[item.key] = {
            value: shown(declaration, itemOf(valueOf(state, model, declaration), item.index)),
            label: labelOf(item.label),
            ...(declaration.min !== undefined && { min: declaration.min }),
            ...(declaration.max !== undefined && { max: declaration.max }),
            ...((declaration.step !== undefined || int) && { step: declaration.step ?? 1 }),
            onChange: (input: unknown, _path: string, context: { fromPanel?: boolean; initial?: boolean }) => {
              if (!context.fromPanel || context.initial) return;
              const now = store.getState();
              const scalar = fromShown(declaration, input);
              const old = valueOf(now, model, declaration);
              const value =
                item.index < 0
                  ? scalar
                  : (old as readonly OwnUniformScalar[]).map((x, i) => (i === item.index ? scalar : x));
              const values = { ...now.uniforms[model], [declaration.name]: value };
              store.change({ uniforms: { ...now.uniforms, [model]: values } });
            },
          } as Schema[string];
        }
      return schema;
    },
    { store: levaStore },
    [model, uniforms],
  );
  const setInputs = set as (values: Record<string, unknown>) => void;

  // The inputs follow the store: after a change of the `uniforms` prop, each shows its value.
  useLayoutEffect(
    () =>
      store.subscribe((state, previous) => {
        if (state.uniforms === previous.uniforms) return;
        const values: Record<string, unknown> = {};
        for (const declaration of uniforms)
          for (const item of items(model, declaration, suffix)) {
            const want = shown(declaration, itemOf(valueOf(state, model, declaration), item.index));
            if (JSON.stringify(levaStore.get(item.key)) !== JSON.stringify(want)) values[item.key] = want;
          }
        if (Object.keys(values).length > 0) setInputs(values);
      }),
    [store, levaStore, setInputs, suffix, model, uniforms],
  );
}
