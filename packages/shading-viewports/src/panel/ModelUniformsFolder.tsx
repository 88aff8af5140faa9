import { LevaPanel, useCreateStore } from 'leva';
import { useState } from 'react';
import { customModel, type ShadingModel } from '../models/shadingModels';
import type { ShadingStore } from '../store/createShadingStore';
import { Disclosure } from './Disclosure';
import { LEVA_PANEL_PROPS, VISUALLY_HIDDEN } from './panelStyles';
import { useModelUniformControls } from './useModelUniformControls';

/** Props of one model's folder of its own uniforms. */
export interface ModelUniformsFolderProps {
  store: ShadingStore;
  model: ShadingModel;
  /** The instance's suffix of leva keys. */
  suffix: string;
}

/**
 * The own uniforms of a model made by `defineShadingModel` (none for a built-in model, or one without uniforms): a
 * folded disclosure button over a leva store and panel of their own, as the debug views' folders. Each input is named
 * with its model ("Toon: bands"); the model's name is visually hidden, as the folder's title shows it.
 */
export function ModelUniformsFolder({ store, model, suffix }: ModelUniformsFolderProps) {
  const levaStore = useCreateStore();
  const [open, setOpen] = useState(false);
  const found = customModel(model);
  useModelUniformControls(store, levaStore, model, suffix, (label) => (
    <>
      <span style={VISUALLY_HIDDEN}>{found?.label ?? model}: </span>
      {label}
    </>
  ));
  if (!found || found.uniforms.length === 0) return null;
  return (
    <Disclosure kind="folder" title={`${found.label} uniforms`} open={open} onToggle={() => setOpen((now) => !now)}>
      <LevaPanel store={levaStore} {...LEVA_PANEL_PROPS} />
    </Disclosure>
  );
}
