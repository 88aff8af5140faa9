import { LevaPanel, useCreateStore } from 'leva';
import { useLayoutEffect, useRef } from 'react';
import type { ShadingStore } from '../store/createShadingStore';
import type { ShadingModel } from '../core/shadingModels';
import { useShadingControls, type ControlValues } from './useShadingControls';

/** Props of an instance's leva panel. */
export interface ShadingPanelProps {
  /** The instance's store, which the panel writes. */
  store: ShadingStore;
  /** What the props say the panel shows; a change of them moves the panel's inputs. */
  values: ControlValues;
  /** The panel's export button. */
  onExport: () => void;
  /** The instance's models, left to right: each has a folder of debug views. */
  models: readonly ShadingModel[];
}

// Narrower inputs than leva's default leave room for labels such as "light color".
const panelTheme = { sizes: { controlWidth: '150px' } };

/**
 * The instance's own leva store and panel. Mounted only once the first picture is on screen (ShadingViewports), so
 * the panel's inputs, like its DOM, cost nothing before the first frame; it starts from the values of that moment.
 */
export function ShadingPanel({ store, values, onExport, models }: ShadingPanelProps) {
  const levaStore = useCreateStore();
  const setControls = useShadingControls(store, levaStore, values, onExport, models);
  // A prop change moves the panel (the store already has it); the user's own panel changes stay until then.
  const valuesKey = JSON.stringify(values);
  const shown = useRef(valuesKey);
  useLayoutEffect(() => {
    if (shown.current === valuesKey) return;
    shown.current = valuesKey;
    setControls(JSON.parse(valuesKey) as ControlValues);
  }, [valuesKey, setControls]);
  return <LevaPanel store={levaStore} fill flat theme={panelTheme} titleBar={{ title: 'Shading', drag: false, filter: false }} />;
}
