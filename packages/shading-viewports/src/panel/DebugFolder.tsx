import { LevaPanel, useCreateStore } from 'leva';
import { useMemo, useState } from 'react';
import { SHADING_MODEL_LABELS, type ShadingModel } from '../models/shadingModels';
import type { ShadingStore } from '../store/createShadingStore';
import { Disclosure } from './Disclosure';
import { LEVA_PANEL_PROPS, VISUALLY_HIDDEN } from './panelStyles';
import { useBoundControls } from './useBoundControls';
import { folderInputsOf } from './useShadingControls';

/** Props of one model's folder of debug views. */
export interface DebugFolderProps {
  store: ShadingStore;
  model: ShadingModel;
  /** The instance's suffix of leva keys (useBoundControls). */
  suffix: string;
}

/**
 * One model's debug views (normals, wireframe, light marker): a folded disclosure button over a leva store and panel of
 * their own. Each checkbox is named with its model ("Phong: wireframe"); the model's name is visually hidden, as the
 * folder's title shows it.
 */
export function DebugFolder({ store, model, suffix }: DebugFolderProps) {
  const levaStore = useCreateStore();
  const inputs = useMemo(() => folderInputsOf(model), [model]);
  const [open, setOpen] = useState(false);
  useBoundControls(store, levaStore, inputs, suffix, (input) => (
    <>
      <span style={VISUALLY_HIDDEN}>{SHADING_MODEL_LABELS[model] ?? model}: </span>
      {input.label}
    </>
  ));
  const title = inputs[0]?.input.folder?.title;
  if (!title) return null;
  return (
    <Disclosure kind="folder" title={title} open={open} onToggle={() => setOpen((now) => !now)}>
      <LevaPanel store={levaStore} {...LEVA_PANEL_PROPS} />
    </Disclosure>
  );
}
