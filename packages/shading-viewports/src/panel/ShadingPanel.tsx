import { LevaPanel, useCreateStore } from 'leva';
import type { ShadingModel } from '../core/shadingModels';
import type { ShadingStore } from '../store/createShadingStore';
import { useShadingControls } from './useShadingControls';

/** Props of an instance's leva panel. */
export interface ShadingPanelProps {
  /** The instance's store, which the panel shows and writes. */
  store: ShadingStore;
  /** The panel's export button. */
  onExport: () => void;
  /** The panel's embed-code button. */
  onEmbedCode: () => void;
  /** Starts folded to its title bar (below the pictures on a narrow screen); read when the panel mounts. */
  collapsed: boolean;
  /** The instance's models, left to right: each has a folder of debug views. */
  models: readonly ShadingModel[];
}

// Narrower inputs than leva's default leave room for labels such as "light color".
const panelTheme = { sizes: { controlWidth: '150px' } };

/**
 * The instance's own leva store and panel. Mounted only once the first picture is on screen (ShadingViewports), so
 * the panel's inputs, like its DOM, cost nothing before the first frame; it starts from the store of that moment.
 */
export function ShadingPanel({ store, onExport, onEmbedCode, collapsed, models }: ShadingPanelProps) {
  const levaStore = useCreateStore();
  useShadingControls(store, levaStore, onExport, onEmbedCode, models);
  // leva reads `collapsed` once, when the panel mounts; after that the title bar's chevron decides.
  return <LevaPanel store={levaStore} fill flat collapsed={collapsed} theme={panelTheme} titleBar={{ title: 'Shading', drag: false, filter: false }} />;
}
