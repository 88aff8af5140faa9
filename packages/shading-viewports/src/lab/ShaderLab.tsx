import {
  lazy,
  Suspense,
  useCallback,
  useEffect,
  useMemo,
  useRef,
  useState,
  type CSSProperties,
  type KeyboardEvent,
  type Ref,
} from 'react';
import { LabBindings } from './bindings/LabBindings';
import { useEditorTabs } from './editor/useEditorTabs';
import { LabHandIn } from './handIn/LabHandIn';
import { LabInspector } from './inspect/LabInspector';
import { useInspection } from './inspect/useInspection';
import { LAB_CSS } from './labStyles';
import type { LabCompileEvent } from './run/compileEvent';
import { labAnnouncement } from './run/labAnnouncement';
import { NO_WEBGL } from './run/labMessages';
import { LabModel } from './run/LabModel';
import { createLabReferences } from './run/labReferences';
import { DEFAULT_TOLERANCES } from '../grading';
import { EMPTY_RUN } from './run/ModelRun';
import { useModelRuns } from './run/useModelRuns';
import { usePrograms } from './run/usePrograms';
import type { LabVerdictEvent } from './run/verdictEvent';
import { activeScene } from './scene/activeScene';
import { LabSceneControls } from './scene/LabSceneControls';
import { turnByKey, useLabPointer } from './scene/useLabPointer';
import { LabSplitter, useEditorShare } from './layout/LabSplitter';
import { ModelStrip } from './layout/ModelStrip';
import type { ShadingModel } from '../models/shadingModels';
import { withStarters } from './state/completeLabState';
import { LabStarters } from './state/LabStarters';
import type { LabState } from './state/LabState';
import { useLabState } from './state/useLabState';
import { useLabHandle, type ShaderLabHandle } from './useLabHandle';

// CodeMirror comes with the first lab on the page, not with the package's entry.
const LabEditorView = lazy(() =>
  import('./editor/LabEditorView').then((module) => ({ default: module.LabEditorView })),
);

export interface ShaderLabProps {
  /** The state to start from (sources, bindings, scene…), completed from the starters; a new object changes what differs from the last one, default: none. */
  initialState?: Partial<LabState>;
  /** URL of a grading config (the CLI's): its scenes, tolerances, file names and bindings apply, default: none. */
  config?: string | null;
  /** Origins besides the page's own that a config's model modules may be loaded from (docs/models.md); set by the page, never from a URL, default: none. */
  allowModelOrigins?: readonly string[];
  /** Called when a model's program compiled and drew, or failed, default: none. */
  onCompile?: (event: LabCompileEvent) => void;
  /** Called with each new verdict of a model in a scene, default: none. */
  onVerdict?: (event: LabVerdictEvent) => void;
  /** Called after each change of the state (to keep a share link), default: none. */
  onStateChange?: (state: LabState) => void;
  /** Called with an error the lab shows (a config that cannot be read), default: none. */
  onError?: (error: Error) => void;
  /** Receives the handle: inspect, getState, setState, verdicts, shareLink. */
  ref?: Ref<ShaderLabHandle>;
  className?: string;
  style?: CSSProperties;
}

/**
 * The shader lab: the student's own GLSL for each model in an editor, compiled again shortly after typing stops, drawn
 * beside the reference renderer's picture of the same scene with the difference heat map and the grading CLI's verdict;
 * a pixel inspector; drag to turn, sliders for the light, material and zoom, a grading config's scenes. It lays out
 * the panels; the work is in the hooks (useLabState, usePrograms, useModelRuns, useEditorTabs, useInspection…).
 */
export function ShaderLab({
  initialState,
  config: configUrl = null,
  allowModelOrigins,
  onCompile,
  onVerdict,
  onStateChange,
  onError,
  ref,
  className,
  style,
}: ShaderLabProps) {
  const callbacks = useRef({ onCompile, onVerdict, onStateChange, onError });
  useEffect(() => {
    callbacks.current = { onCompile, onVerdict, onStateChange, onError };
  });
  const reportError = useCallback((error: Error) => callbacks.current.onError?.(error), []);
  const { state, setState, config, configError, configPending } = useLabState(
    initialState,
    configUrl,
    reportError,
    allowModelOrigins,
  );
  useEffect(() => {
    callbacks.current.onStateChange?.(state);
  }, [state]);
  const [references] = useState(createLabReferences);
  useEffect(() => () => references.dispose(), [references]);
  const programs = usePrograms(state, config);
  const { runs, onRun } = useModelRuns(callbacks);
  const [moving, setMoving] = useState(false);
  const { inspection, pinned, point, onCursorKey, unpin } = useInspection(runs, references);
  const [share, setShare] = useEditorShare();
  const { tabs, marks, onChange } = useEditorTabs(state, runs, setState);
  useLabHandle(ref, { state, setState, config, runs, references });

  const scene = useMemo(() => activeScene(state, config), [state, config]);
  const rotation = useCallback(() => state.scene.rotation, [state.scene.rotation]);
  const onPointer = useLabPointer(rotation, setState, setMoving, point);
  // On a focused picture the arrow keys move the inspector's cursor; with Shift they turn the mesh.
  const onKey = useCallback(
    (model: ShadingModel, event: KeyboardEvent<HTMLElement>, size: { width: number; height: number }) =>
      event.shiftKey ? turnByKey(event.key, setState) : onCursorKey(model, event, size),
    [setState, onCursorKey],
  );
  // The model being edited is the open tab's; its pictures come first, beside the editor.
  const tabModel = state.tab.split('.')[0] as ShadingModel;
  const edited = state.models.includes(tabModel) ? tabModel : state.models[0];
  const onEdit = useCallback(
    (model: ShadingModel) =>
      setState((old) => {
        const stage = old.tab.split('.')[1] ?? 'fragment';
        return { ...old, tab: `${model}.${stage}` };
      }),
    [setState],
  );
  const ordered = edited ? [edited, ...state.models.filter((m) => m !== edited)] : state.models;
  const onBindings = useCallback(
    (bindings: LabState['bindings']) => setState((old) => ({ ...old, bindings })),
    [setState],
  );
  const failures = state.models.filter((model) => runs[model]?.status === 'error');
  const settled = state.models.every((m) => ['ok', 'error', 'unavailable'].includes(runs[m]?.status ?? ''));

  const modelView = (model: ShadingModel) => {
    const program = programs[model];
    // Each model keeps its place in one list, keyed, so that a change of the edited model moves it without drawing it anew.
    return program ? (
      <div key={model} className={model === edited ? 'sv-lab-slot sv-lab-slot-edited' : 'sv-lab-slot'}>
        <LabModel
          model={model}
          program={program}
          scene={scene}
          pixelRatio={config?.devicePixelRatio ?? 1}
          references={references}
          tolerances={config?.tolerances ?? DEFAULT_TOLERANCES}
          moving={moving}
          run={runs[model] ?? EMPTY_RUN}
          onRun={onRun}
          onPointer={onPointer}
          onKey={onKey}
          cursor={inspection?.model === model ? { x: inspection.x, y: inspection.y, pinned } : null}
        >
          {(inspection ? inspection.model === model : model === edited) && (
            <LabInspector inspection={inspection} pinned={pinned} onUnpin={unpin} />
          )}
        </LabModel>
      </div>
    ) : null;
  };

  return (
    <div
      className={['sv-lab', className].filter(Boolean).join(' ')}
      style={{ ...style, ['--sv-lab-editor-share' as string]: `${share}%` }}
      data-shading-lab=""
      data-lab-ready={settled && !configPending ? 'true' : 'false'}
    >
      <style>{LAB_CSS}</style>
      <header className="sv-lab-head">
        <h2>Shader lab</h2>
        <p>
          Write the lighting where each shader says TODO: when you stop typing, your picture is drawn beside the
          reference’s and judged. Point at a pixel to see the values behind it.
        </p>
      </header>
      <div className="sv-lab-main">
        {state.models.some((m) => runs[m]?.status === 'unavailable') && (
          <p role="alert" className="sv-lab-errors" data-lab-no-webgl="">
            {NO_WEBGL}
          </p>
        )}
        {configError && (
          <p role="alert" className="sv-lab-errors">
            {configError}
          </p>
        )}
        {edited && <ModelStrip models={state.models} runs={runs} edited={edited} onEdit={onEdit} />}
        {configPending ? (
          <p role="status" data-lab-config-pending="">
            Loading the grading config…
          </p>
        ) : (
          ordered.map(modelView)
        )}
        <LabSceneControls state={state} config={config} onChange={setState} />
      </div>
      <LabSplitter share={share} onShare={setShare} />
      <div className="sv-lab-side">
        <Suspense fallback={<p role="status">Loading the editor…</p>}>
          <LabEditorView
            tabs={tabs}
            active={state.tab}
            onTab={(tab) => setState((old) => ({ ...old, tab }))}
            onChange={onChange}
            marks={marks}
          />
        </Suspense>
        {failures.length > 0 && (
          <pre className="sv-lab-errors" data-lab-errors="">
            {failures.map((model) => runs[model]?.error?.message ?? '').join('\n\n')}
          </pre>
        )}
        <LabHandIn
          state={state}
          files={config?.models ?? {}}
          onOpen={(change) => setState((old) => ({ ...old, ...change }))}
        />
        <LabStarters
          convention={state.convention}
          onChoose={(convention) => setState((old) => withStarters(old, convention))}
        />
        <LabBindings models={state.models} programs={programs} bindings={state.bindings} onChange={onBindings} />
        <p className="sv-lab-visually-hidden" aria-live="polite" role="status" data-lab-announce="">
          {labAnnouncement(state.models, runs)}
        </p>
      </div>
    </div>
  );
}
