import { LevaPanel, useCreateStore } from 'leva';
import { useCallback, useId, useRef, useState, useSyncExternalStore } from 'react';
import { SHADING_MODEL_LABELS, type ShadingModel } from '../models/shadingModels';
import type { EmbedCode } from '../export/embedCode';
import type { ShadingStore } from '../store/createShadingStore';
import { DebugFolder } from './DebugFolder';
import { Disclosure } from './Disclosure';
import { downloadBlob } from './downloadBlob';
import { EmbedCodeBox, type CopyState } from './EmbedCodeBox';
import { LEVA_PANEL_PROPS, PANEL_CLASS, PANEL_CSS } from './panelStyles';
import { ACTION_LABELS, usePanelActions } from './usePanelActions';
import { useShadingControls } from './useShadingControls';
import { ModelUniformsFolder } from './ModelUniformsFolder';

/** The figure's `label` prop, read from the store where the prop table puts one there. */
function labelIn(store: ShadingStore): string | undefined {
  const label = (store.getState() as unknown as Record<string, unknown>).label;
  return typeof label === 'string' && label.trim() !== '' ? label : undefined;
}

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
  /**
   * The figure's label, which names the panel's group, so that two figures' panels are told apart; default: the
   * store's `label` where it has one, else the models' names.
   */
  label?: string;
}

/**
 * The instance's panel: its own title-bar button over leva's inputs, a folder of debug views per model, the buttons
 * (reset view, export PNG, embed code) and the box the embed-code button opens after them, all in a group named after
 * the figure. Mounted only once the first picture is on screen (ShadingViewports, which also loads this module then),
 * so the panel's inputs, like its DOM and its code, cost nothing before the first frame; it starts from the store of
 * that moment. The embed-code button copies the `<shading-viewports>` tag in its own click, while the browser still
 * counts it as the user's gesture.
 */
export function ShadingPanel({ store, toPNG, onError, embedCode, collapsed, models, label }: ShadingPanelProps) {
  const mainStore = useCreateStore();
  const actionStore = useCreateStore();
  const suffix = `_${useId().replace(/[^A-Za-z0-9]/g, '')}`;
  const [open, setOpen] = useState(!collapsed);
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
  // What a double-click does for one view, for all of them: the `rotation` prop given again puts each view back.
  const resetView = useCallback(() => store.change({ rotation: store.getState().rotation }), [store]);
  const actionsRef = useRef<HTMLDivElement>(null);
  const closeEmbedCode = useCallback(() => {
    setShown(null);
    const buttons = actionsRef.current?.querySelectorAll('button') ?? [];
    Array.from(buttons)
      .find((button) => button.textContent === ACTION_LABELS.embedCode)
      ?.focus();
  }, []);
  useShadingControls(store, mainStore, suffix);
  usePanelActions(actionStore, suffix, { resetView, exportPng: onExport, embedCode: showEmbedCode });
  const storeLabel = useSyncExternalStore(store.subscribe, () => labelIn(store));
  const names = models.map((model) => SHADING_MODEL_LABELS[model] ?? model).join(', ');
  return (
    <div role="group" aria-label={`Shading controls: ${label ?? storeLabel ?? names}`} className={PANEL_CLASS}>
      {/* React puts it in the document's head, once for every panel of the page. */}
      <style href="shading-viewports-panel" precedence="default">
        {PANEL_CSS}
      </style>
      <Disclosure kind="title" title="Shading" open={open} onToggle={() => setOpen((now) => !now)}>
        <LevaPanel store={mainStore} {...LEVA_PANEL_PROPS} />
        {[...new Set(models)].map((model) => (
          <DebugFolder key={model} store={store} model={model} suffix={suffix} />
        ))}
        {[...new Set(models)].map((model) => (
          <ModelUniformsFolder key={model} store={store} model={model} suffix={suffix} />
        ))}
        <div ref={actionsRef}>
          <LevaPanel store={actionStore} {...LEVA_PANEL_PROPS} />
        </div>
        {shown && <EmbedCodeBox code={shown.code} copy={shown.copy} onClose={closeEmbedCode} />}
      </Disclosure>
    </div>
  );
}
