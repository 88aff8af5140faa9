import { button, folder, useControls, type useCreateStore } from 'leva';
import { useCallback, useId, useLayoutEffect, useRef } from 'react';
import { Vector3 } from 'three';
import type { ShadingStore } from '../store/createShadingStore';
import { MATERIAL_PRESETS, MATERIAL_PRESET_NAMES, isMaterialPresetName } from '../core/materialPresets';
import { RENDER_MODES, type RenderMode } from '../mesh/modeGeometry';
import { NORMAL_MATRIX_MODES, type NormalMatrixMode, type ResolvedProps } from '../props/resolveProps';
import { parseColor, toHex } from '../core/parseColor';
import { DEBUG_VIEW_NAMES, type DebugViews } from '../core/debugViews';
import { SHADING_MODELS, type ShadingModel } from '../core/shadingModels';

/** The key of a debug checkbox in `ControlValues`, e.g. `phongNormals`. */
export type DebugControlKey = `${ShadingModel}${Capitalize<keyof DebugViews>}`;

/** The key of the checkbox for one model's debug view. */
export function debugControlKey(model: ShadingModel, view: keyof DebugViews): DebugControlKey {
  return `${model}${view[0]!.toUpperCase()}${view.slice(1)}` as DebugControlKey;
}

/** The values the panel shows, as leva holds them. */
export interface ControlValues {
  lightX: number;
  lightY: number;
  lightZ: number;
  lightColor: string;
  zoom: number;
  material: string;
  ambient: string;
  diffuse: string;
  specular: string;
  shininess: number;
  linked: boolean;
  mode: RenderMode;
  pointSize: number;
  scaleX: number;
  scaleY: number;
  scaleZ: number;
  normalMatrix: NormalMatrixMode;
  /** One checkbox per model and debug view: `flatNormals`, `flatWireframe`, `flatLight`, `gouraudNormals`, … */
  debug: Record<DebugControlKey, boolean>;
}

/** The panel values that show the given (resolved) props. */
export function controlValuesFor(props: ResolvedProps, linked: boolean): ControlValues {
  const { lightPosition: light, material, scale } = props;
  return {
    lightX: light[0],
    lightY: light[1],
    lightZ: light[2],
    lightColor: toHex(props.lightColor),
    zoom: props.zoom,
    material: props.materialName,
    ambient: toHex(material.ambient),
    diffuse: toHex(material.diffuse),
    specular: toHex(material.specular),
    shininess: material.shininess,
    linked,
    mode: props.mode,
    pointSize: props.pointSize,
    scaleX: scale[0],
    scaleY: scale[1],
    scaleZ: scale[2],
    normalMatrix: props.normalMatrix,
    debug: Object.fromEntries(
      SHADING_MODELS.flatMap((model) => DEBUG_VIEW_NAMES.map((view) => [debugControlKey(model, view), props.debug[model][view]])),
    ) as Record<DebugControlKey, boolean>,
  };
}

/** The panel's values in the flat form leva's `set` takes (debug checkboxes at the top level). */
function flatValues(values: Partial<ControlValues>): Record<string, unknown> {
  const { debug, ...rest } = values;
  return { ...rest, ...debug };
}

/** A leva store, as `useCreateStore` makes one per instance. */
export type LevaStore = ReturnType<typeof useCreateStore>;

interface ChangeContext {
  fromPanel?: boolean;
  initial?: boolean;
}

/**
 * The instance's leva controls, bound to its store. A change made in the panel goes straight into the store (which
 * writes the uniforms and asks the canvases for one frame) through leva's transient `onChange`, so moving a slider
 * never re-renders React. A folder per model holds its debug views; the last button downloads the PNG export
 * (`onExport`). Returns leva's `set`, with which the component makes the panel follow its props.
 */
export function useShadingControls(
  store: ShadingStore,
  levaStore: LevaStore,
  initial: ControlValues,
  onExport: () => void,
  models: readonly ShadingModel[] = SHADING_MODELS,
) {
  const exportRef = useRef(onExport);
  exportRef.current = onExport;
  // Only the instance's own models have a debug folder; leva asks each folder's `render` whether to show it.
  const modelsRef = useRef(models);
  modelsRef.current = models;
  // leva uses each key as the id of its input: a per-instance suffix keeps labels pointing at their own panel's
  // inputs when a page holds several instances.
  const suffix = `_${useId().replace(/[^A-Za-z0-9]/g, '')}`;
  const fromPanel = <T,>(apply: (value: T) => void) => (value: T, _path: string, context: ChangeContext) => {
    // Values that the component sets from its props are already in the store, and so are the values leva reports
    // when the panel mounts (leva marks those as from the panel too, with `initial`).
    if (context.fromPanel && !context.initial) apply(value);
  };
  const moveLight = (axis: 0 | 1 | 2) =>
    fromPanel((value: number) => {
      const position = new Vector3().copy(store.getState().lightPosition).setComponent(axis, value);
      store.change({ lightPosition: position });
    });
  const scaleAxis = (axis: 0 | 1 | 2) =>
    fromPanel((value: number) => {
      if (!(value > 0)) return;
      store.change({ scale: new Vector3().copy(store.getState().scale).setComponent(axis, value) });
    });
  const setColour = (key: 'ambient' | 'diffuse' | 'specular') =>
    fromPanel((value: string) => {
      const colour = parseColor(value);
      const { material } = store.getState();
      // A colour picked in the panel is exact to 1/255; keep the preset's own value when it rounds to the same.
      if (!colour || toHex(material[key]) === toHex(colour)) return;
      store.change({ material: { ...material, [key]: colour } });
      setControls({ material: 'custom' });
    });

  const setDebug = (model: ShadingModel, view: keyof DebugViews) =>
    fromPanel((on: boolean) => {
      const { debug } = store.getState();
      if (debug[model][view] !== on) store.change({ debug: { ...debug, [model]: { ...debug[model], [view]: on } } });
    });
  // Folder titles are shown as written; leva keys them by title within this instance's own store.
  const debugFolders = Object.fromEntries(
    SHADING_MODELS.map((model) => [
      `debug ${model}`,
      folder(
        Object.fromEntries(
          DEBUG_VIEW_NAMES.map((view) => {
            const key = debugControlKey(model, view);
            return [`${key}${suffix}`, { value: initial.debug[key], label: view, onChange: setDebug(model, view) }];
          }),
        ),
        { collapsed: true, render: () => modelsRef.current.includes(model) },
      ),
    ]),
  );

  const [, setSuffixed] = useControls(
    () => ({
      [`lightX${suffix}`]: { value: initial.lightX, min: -20, max: 20, step: 0.1, label: 'light x', onChange: moveLight(0) },
      [`lightY${suffix}`]: { value: initial.lightY, min: -20, max: 20, step: 0.1, label: 'light y', onChange: moveLight(1) },
      [`lightZ${suffix}`]: { value: initial.lightZ, min: -20, max: 20, step: 0.1, label: 'light z', onChange: moveLight(2) },
      [`lightColor${suffix}`]: {
        value: initial.lightColor,
        label: 'light color',
        onChange: fromPanel((value: string) => {
          const colour = parseColor(value);
          if (colour && toHex(colour) !== toHex(store.getState().lightColor)) store.change({ lightColor: colour });
        }),
      },
      [`zoom${suffix}`]: { value: initial.zoom, min: 0.25, max: 4, step: 0.01, label: 'zoom', onChange: fromPanel((zoom: number) => store.change({ zoom })) },
      [`material${suffix}`]: {
        value: initial.material,
        options: [...MATERIAL_PRESET_NAMES, 'custom'],
        label: 'material',
        onChange: fromPanel((name: string) => {
          if (!isMaterialPresetName(name)) return;
          const material = MATERIAL_PRESETS[name];
          store.change({ material });
          setControls({ ambient: toHex(material.ambient), diffuse: toHex(material.diffuse), specular: toHex(material.specular), shininess: material.shininess });
        }),
      },
      [`ambient${suffix}`]: { value: initial.ambient, label: 'ambient', onChange: setColour('ambient') },
      [`diffuse${suffix}`]: { value: initial.diffuse, label: 'diffuse', onChange: setColour('diffuse') },
      [`specular${suffix}`]: { value: initial.specular, label: 'specular', onChange: setColour('specular') },
      [`shininess${suffix}`]: {
        value: initial.shininess,
        min: 1,
        max: 256,
        step: 0.1,
        label: 'shininess',
        onChange: fromPanel((shininess: number) => {
          store.change({ material: { ...store.getState().material, shininess } });
          setControls({ material: 'custom' });
        }),
      },
      [`linked${suffix}`]: { value: initial.linked, label: 'linked', onChange: fromPanel((linked: boolean) => store.change({ linked })) },
      [`mode${suffix}`]: {
        value: initial.mode,
        options: [...RENDER_MODES],
        label: 'draw as',
        onChange: fromPanel((mode: RenderMode) => store.change({ mode })),
      },
      [`pointSize${suffix}`]: {
        value: initial.pointSize,
        min: 1,
        max: 16,
        step: 0.5,
        label: 'point size',
        onChange: fromPanel((pointSize: number) => store.change({ pointSize })),
      },
      [`scaleX${suffix}`]: { value: initial.scaleX, min: 0.1, max: 3, step: 0.05, label: 'scale x', onChange: scaleAxis(0) },
      [`scaleY${suffix}`]: { value: initial.scaleY, min: 0.1, max: 3, step: 0.05, label: 'scale y', onChange: scaleAxis(1) },
      [`scaleZ${suffix}`]: { value: initial.scaleZ, min: 0.1, max: 3, step: 0.05, label: 'scale z', onChange: scaleAxis(2) },
      [`normalMatrix${suffix}`]: {
        value: initial.normalMatrix,
        options: [...NORMAL_MATRIX_MODES],
        label: 'normals by',
        onChange: fromPanel((normalMatrix: NormalMatrixMode) => store.change({ normalMatrix })),
      },
      ...debugFolders,
      // leva labels a button with its key unless told otherwise.
      [`exportPng${suffix}`]: { ...button(() => exportRef.current()), label: 'export PNG' },
    }),
    { store: levaStore },
  );
  const setControls = useCallback(
    (values: Partial<ControlValues>) => {
      const suffixed: Record<string, unknown> = {};
      for (const [key, value] of Object.entries(flatValues(values))) suffixed[`${key}${suffix}`] = value;
      (setSuffixed as (values: Record<string, unknown>) => void)(suffixed);
    },
    [setSuffixed, suffix],
  );
  // leva works out which folders show when its store changes: a change of models gives it an (empty) change.
  const modelsKey = models.join(',');
  const shownModels = useRef(modelsKey);
  useLayoutEffect(() => {
    if (shownModels.current === modelsKey) return;
    shownModels.current = modelsKey;
    setControls({});
  }, [modelsKey, setControls]);
  return setControls;
}
