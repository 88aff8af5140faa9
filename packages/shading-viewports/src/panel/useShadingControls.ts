import { button, folder, useControls, type useCreateStore } from 'leva';
import { useId, useLayoutEffect, useRef } from 'react';
import type { ShadingModel } from '../models/shadingModels';
import { STORE_PROP_NAMES, specOf, type StoreProps } from '../props/propTable';
import type { PanelInput } from '../props/PropSpec';
import type { ShadingState, ShadingStore } from '../store/createShadingStore';

/** leva's schema type (not exported by leva's entry), as `useControls` takes it. */
type Schema = Exclude<Parameters<typeof useControls>[0], string | (() => unknown)>;

/** A leva store, as `useCreateStore` makes one per instance. */
export type LevaStore = ReturnType<typeof useCreateStore>;

type InputValue = number | string | boolean;

interface ChangeContext {
  fromPanel?: boolean;
  initial?: boolean;
}

/** Every panel input of the table, with the prop it belongs to, in table order. */
const INPUTS: { prop: keyof StoreProps; input: PanelInput<unknown> }[] = STORE_PROP_NAMES.flatMap((prop) =>
  (specOf(prop).panel ?? []).map((input) => ({ prop, input })),
);

/**
 * The instance's leva controls, made from the prop table's panel inputs and bound to the instance's store. A change
 * in the panel goes straight into the store (which writes the uniforms and asks the canvases for one frame) through
 * leva's transient `onChange`, so moving a slider never re-renders React. Every change of a prop in the store, from
 * the panel or from the component's props, sets the inputs of that prop to what they should show. A folder per model
 * holds its debug views, shown only for the instance's own models; the last buttons download the PNG export and
 * copy the embed code.
 */
export function useShadingControls(
  store: ShadingStore,
  levaStore: LevaStore,
  onExport: () => void,
  onEmbedCode: () => void,
  models: readonly ShadingModel[],
) {
  const exportRef = useRef(onExport);
  exportRef.current = onExport;
  const embedCodeRef = useRef(onEmbedCode);
  embedCodeRef.current = onEmbedCode;
  const modelsRef = useRef(models);
  modelsRef.current = models;
  // leva uses each key as the id of its input: a per-instance suffix keeps labels pointing at their own panel's
  // inputs when a page holds several instances.
  const suffix = `_${useId().replace(/[^A-Za-z0-9]/g, '')}`;

  const [, set] = useControls(
    (): Schema => {
      const state = store.getState();
      const schema: Schema = {};
      const folders = new Map<string, { model: ShadingModel; inputs: Schema }>();
      for (const { prop, input } of INPUTS) {
        const entry = {
          value: input.read(state[prop]),
          label: input.label,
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
        if (!input.folder) {
          schema[`${input.key}${suffix}`] = entry;
          continue;
        }
        const group = folders.get(input.folder.title) ?? { model: input.folder.model, inputs: {} };
        group.inputs[`${input.key}${suffix}`] = entry;
        folders.set(input.folder.title, group);
      }
      // Folder titles are shown as written; leva keys them by title within this instance's own store.
      for (const [title, group] of folders)
        schema[title] = folder(group.inputs, {
          collapsed: true,
          render: () => modelsRef.current.includes(group.model),
        });
      // leva labels a button with its key unless told otherwise.
      schema[`exportPng${suffix}`] = { ...button(() => exportRef.current()), label: 'export PNG' };
      schema[`embedCode${suffix}`] = { ...button(() => embedCodeRef.current()), label: 'embed code' };
      return schema;
    },
    { store: levaStore },
  );
  const setInputs = set as (values: Record<string, unknown>) => void;

  // The panel follows the store: after a change of a prop, each of its inputs shows what the new value reads as.
  useLayoutEffect(() => {
    const follow = (state: ShadingState, previous: ShadingState) => {
      const values: Record<string, unknown> = {};
      for (const { prop, input } of INPUTS) {
        if (state[prop] === previous[prop]) continue;
        const path = input.folder ? `${input.folder.title}.${input.key}${suffix}` : `${input.key}${suffix}`;
        const shown = input.read(state[prop]);
        if (levaStore.get(path) !== shown) values[`${input.key}${suffix}`] = shown;
      }
      if (Object.keys(values).length > 0) setInputs(values);
    };
    // The store may have moved between the schema's first values and this effect.
    follow(
      store.getState(),
      Object.fromEntries(STORE_PROP_NAMES.map((prop) => [prop, undefined])) as unknown as ShadingState,
    );
    return store.subscribe(follow);
  }, [store, levaStore, setInputs, suffix]);

  // leva works out which folders show when its store changes: a change of models gives it an (empty) change.
  const modelsKey = models.join(',');
  const shownModels = useRef(modelsKey);
  useLayoutEffect(() => {
    if (shownModels.current === modelsKey) return;
    shownModels.current = modelsKey;
    setInputs({});
  }, [modelsKey, setInputs]);
}
