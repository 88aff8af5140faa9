import { LevaPanel, useCreateStore } from 'leva';
import { useCallback, useState } from 'react';
import type { ShadingModel } from '../models/shadingModels';
import type { EmbedCode } from '../export/embedCode';
import type { ShadingStore } from '../store/createShadingStore';
import { downloadBlob } from './downloadBlob';
import { EmbedCodeBox, type CopyState } from './EmbedCodeBox';
import { useShadingControls } from './useShadingControls';

/** Props of an instance's leva panel. */
export interface ShadingPanelProps {
  /** The instance's store, which the panel shows and writes. */
  store: ShadingStore;
  /** The instance's `toPNG()`, for the panel's export button, which downloads the PNG. */
  toPNG: () => Promise<Blob>;
  /** Where a failed export is reported. */
  onError: (error: Error) => void;
  /** The figure's embed code now, for the panel's embed-code button. */
  embedCode: () => EmbedCode;
  /** Starts folded to its title bar (below the pictures on a narrow screen); read when the panel mounts. */
  collapsed: boolean;
  /** The instance's models, left to right: each has a folder of debug views. */
  models: readonly ShadingModel[];
}

// Narrower inputs than leva's default leave room for labels such as "light color".
const panelTheme = { sizes: { controlWidth: '150px' } };

/**
 * The instance's own leva store and panel, and the box its embed-code button opens above it. Mounted only once the
 * first picture is on screen (ShadingViewports, which also loads this module then), so the panel's inputs, like its
 * DOM and its code, cost nothing before the first frame; it starts from the store of that moment. The button copies
 * the `<shading-viewports>` tag in its own click, while the browser still counts it as the user's gesture.
 */
export function ShadingPanel({ store, toPNG, onError, embedCode, collapsed, models }: ShadingPanelProps) {
  const levaStore = useCreateStore();
  const onExport = useCallback(() => {
    toPNG().then((blob) => downloadBlob(blob, 'shading-viewports.png'), onError);
  }, [toPNG, onError]);
  const [shown, setShown] = useState<{ code: EmbedCode; copy: CopyState } | null>(null);
  const showEmbedCode = useCallback(() => {
    const code = embedCode();
    setShown({ code, copy: 'copying' });
    const answer = (copy: CopyState) => setShown((now) => (now?.code === code ? { code, copy } : now));
    if (!navigator.clipboard) answer('blocked');
    else
      navigator.clipboard.writeText(code.html).then(
        () => answer('copied'),
        () => answer('blocked'),
      );
  }, [embedCode]);
  useShadingControls(store, levaStore, onExport, showEmbedCode, models);
  return (
    <>
      {shown && <EmbedCodeBox code={shown.code} copy={shown.copy} onClose={() => setShown(null)} />}
      {/* leva reads `collapsed` once, when the panel mounts; after that the title bar's chevron decides. */}
      <LevaPanel
        store={levaStore}
        fill
        flat
        collapsed={collapsed}
        theme={panelTheme}
        titleBar={{ title: 'Shading', drag: false, filter: false }}
      />
    </>
  );
}
