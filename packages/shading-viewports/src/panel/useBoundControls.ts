import { useControls, type useCreateStore } from 'leva';
import { useLayoutEffect, type ReactNode } from 'react';
import { STORE_PROP_NAMES, specOf, type StoreProps } from '../props/propTable';
import type { PanelInput } from '../props/PropSpec';
import type { ShadingState, ShadingStore } from '../store/createShadingStore';

/** leva's schema type (not exported by leva's entry), as `useControls` takes it. */
export type Schema = Exclude<Parameters<typeof useControls>[0], string | (() => unknown)>;

/** A leva store, as `useCreateStore` makes one per instance (and one per folder of debug views). */
export type LevaStore = ReturnType<typeof useCreateStore>;

/** One panel input of the prop table, with the prop it belongs to. */
export interface BoundInput {
  prop: keyof StoreProps;
  input: PanelInput<unknown>;
}

type InputValue = number | string | boolean;

interface ChangeContext {
  fromPanel?: boolean;
  initial?: boolean;
}

/** Every panel input of the table, with the prop it belongs to, in table order. */
export const PANEL_INPUTS: readonly BoundInput[] = STORE_PROP_NAMES.flatMap((prop) =>
  (specOf(prop).panel ?? []).map((input) => ({ prop, input })),
);

/**
 * leva controls for `inputs`, in `levaStore`, bound to the instance's store. A change in the panel goes straight into
 * the store (which writes the uniforms and asks the canvases for one frame) through leva's transient `onChange`, so
 * moving a slider never re-renders React. Every change of a prop in the store, from the panel or from the component's
 * props, sets the inputs of that prop to what they should show. leva uses each key as the id of its input, so `suffix`
 * (one per instance) keeps labels pointing at their own panel's inputs when a page holds several instances. `labelOf`
 * gives an input's label (its table label by default); `extra` adds inputs of the panel's own (its buttons).
 */
export function useBoundControls(
  store: ShadingStore,
  levaStore: LevaStore,
  inputs: readonly BoundInput[],
  suffix: string,
  labelOf: (input: PanelInput<unknown>) => ReactNode = (input) => input.label,
  extra: () => Schema = () => ({}),
) {
  const [, set] = useControls(
    (): Schema => {
      const state = store.getState();
      const schema: Schema = {};
      for (const { prop, input } of inputs) {
        schema[`${input.key}${suffix}`] = {
          value: input.read(state[prop]),
          label: labelOf(input),
          ...input.settings,
          ...(input.settings?.options && { options: [...input.settings.options] }),
          onChange: (value: InputValue, _path: string, context: ChangeContext) => {
            // Values set from the store are already in it, and so are those leva reports when the panel mounts (leva
            // marks those as from the panel too, with `initial`).
            if (!context.fromPanel || context.initial) return;
            const next = input.write(store.getState()[prop], value);
            if (next !== undefined) store.change({ [prop]: next });
          },
        } as Schema[string];
      }
      return { ...schema, ...extra() };
    },
    { store: levaStore },
  );
  const setInputs = set as (values: Record<string, unknown>) => void;

  // The panel follows the store: after a change of a prop, each of its inputs shows what the new value reads as.
  useLayoutEffect(() => {
    const follow = (state: ShadingState, previous: ShadingState) => {
      const values: Record<string, unknown> = {};
      for (const { prop, input } of inputs) {
        if (state[prop] === previous[prop]) continue;
        const shown = input.read(state[prop]);
        if (levaStore.get(`${input.key}${suffix}`) !== shown) values[`${input.key}${suffix}`] = shown;
      }
      if (Object.keys(values).length > 0) setInputs(values);
    };
    // The store may have moved between the schema's first values and this effect.
    follow(
      store.getState(),
      Object.fromEntries(STORE_PROP_NAMES.map((prop) => [prop, undefined])) as unknown as ShadingState,
    );
    return store.subscribe(follow);
  }, [store, levaStore, setInputs, suffix, inputs]);
}
