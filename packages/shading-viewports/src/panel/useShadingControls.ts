import type { ShadingModel } from '../models/shadingModels';
import type { ShadingStore } from '../store/createShadingStore';
import { PANEL_INPUTS, useBoundControls, type BoundInput, type LevaStore } from './useBoundControls';

/** The panel's own inputs: those of the prop table outside a folder, in table order. */
export const MAIN_INPUTS: readonly BoundInput[] = PANEL_INPUTS.filter(({ input }) => !input.folder);

/** The inputs of `model`'s folder (its debug views), in table order. */
export function folderInputsOf(model: ShadingModel): readonly BoundInput[] {
  return PANEL_INPUTS.filter(({ input }) => input.folder?.model === model);
}

/**
 * The instance's main leva controls (light, material, zoom…), made from the prop table's panel inputs outside a folder
 * and bound to the instance's store (useBoundControls). The folders of debug views have stores of their own
 * (DebugFolder), so that the panel, not leva, owns their disclosure buttons.
 */
export function useShadingControls(store: ShadingStore, levaStore: LevaStore, suffix: string) {
  useBoundControls(store, levaStore, MAIN_INPUTS, suffix);
}
