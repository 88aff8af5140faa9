import {
  lazy,
  Suspense,
  useCallback,
  useEffect,
  useImperativeHandle,
  useMemo,
  useRef,
  useState,
  type CSSProperties,
  type Ref,
} from 'react';
import { SHADING_MODEL_LABELS, type ShadingModel } from '../models/shadingModels';
import { completeLabState, defaultLabState } from './state/defaultLabState';
import { LabStarters } from './state/LabStarters';
import { NO_WEBGL } from './run/labMessages';
import { starterSources } from './state/starters';
import type { EditorMark } from './editor/glslEditor';
import type { EditorTab } from './editor/LabEditorView';
import { loadLabConfig, type LabConfig } from './scene/labConfig';
import { createLabReferences } from './run/labReferences';
import { LAB_CSS } from './labStyles';
import { DEFAULT_TOLERANCES, type SceneVerdict as LabVerdict } from '../grading';
import { EMPTY_RUN, LabModel, type ModelRun } from './run/LabModel';
import type { LabState } from './state/LabState';
import { compileMarks, describeFailure, type CompileFailure } from './editor/compileMarks';
import { inspectLabPixel, type LabInspection } from './inspect/inspectLabPixel';
import { LabInspector } from './inspect/LabInspector';
import { LabHandIn, shareLinkOf } from './handIn/LabHandIn';
import { activeScene, programsOf, sceneFromConfig, type Programs } from './run/labPrograms';
import { LabSceneControls } from './scene/LabSceneControls';
import { LabBindings } from './bindings/LabBindings';
import { turnByKey, useLabPointer } from './scene/useLabPointer';

// CodeMirror comes with the first lab on the page, not with the package's entry.
const LabEditorView = lazy(() =>
  import('./editor/LabEditorView').then((module) => ({ default: module.LabEditorView })),
);

/** The time after the last keystroke at which the lab compiles again. */
export const COMPILE_DELAY_MS = 300;

/** `compile`: a model's program was compiled and drawn (`ok`), or failed, with its errors on the student's lines. */
export interface LabCompileEvent {
  model: ShadingModel;
  ok: boolean;
  /** Each problem: `stage`, `line` (or null) and `message`, with its `kind`, `name` and `severity` beside them. */
  errors: CompileFailure[];
}

/** `verdict`: a model's picture in a scene against the reference, in the grading CLI's numbers. */
export type LabVerdictEvent = Pick<
  LabVerdict,
  'model' | 'scene' | 'meanError' | 'offFraction' | 'worstError' | 'passed' | 'compared'
>;

/** What a `ref` of `<ShaderLab>` can do. */
export interface ShaderLabHandle {
  /** The values behind pixel (x, y) of `model`'s pictures (canvas pixels, row 0 at the top), or null over the background or before any picture. */
  inspect(model: ShadingModel, x: number, y: number): LabInspection | null;
  /** The whole state: sources, bindings, scene. */
  getState(): LabState;
  /** Replaces the state (or part of it). */
  setState(state: Partial<LabState>): void;
  /** Each model's last verdict. */
  verdicts(): Partial<Record<ShadingModel, LabVerdictEvent>>;
  /** A link to this page that opens the lab as it is now (the state after `#s=`). */
  shareLink(base?: string): Promise<string>;
}

export interface ShaderLabProps {
  /** The state to start from (sources, bindings, scene…), completed from the starters; a new object replaces the state. */
  initialState?: Partial<LabState>;
  /** URL of a grading config (the CLI's): its scenes, tolerances, file names and bindings apply, default: none. */
  config?: string | null;
  onCompile?: (event: LabCompileEvent) => void;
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

const STAGES = ['vertex', 'fragment'] as const;
const key = (stage: 'vertex' | 'fragment') => (stage === 'vertex' ? 'vertexShader' : 'fragmentShader');

/**
 * The shader lab: the student's own GLSL for each model in an editor, compiled again shortly after typing stops, drawn
 * beside the reference renderer's picture of the same scene with the difference heat map and the grading CLI's verdict;
 * a pixel inspector; drag to turn, sliders for the light, material and zoom, a grading config's scenes.
 */
export function ShaderLab({
  initialState,
  config: configUrl = null,
  onCompile,
  onVerdict,
  onStateChange,
  onError,
  ref,
  className,
  style,
}: ShaderLabProps) {
  const [state, setState] = useState<LabState>(() => completeLabState(initialState));
  const [lastInitial, setLastInitial] = useState(initialState);
  if (initialState !== lastInitial) {
    setLastInitial(initialState);
    setState(completeLabState(initialState));
  }
  const [config, setConfig] = useState<LabConfig | null>(null);
  const [configError, setConfigError] = useState<string | null>(null);
  const [references] = useState(createLabReferences);
  useEffect(() => () => references.dispose(), [references]);
  const [runs, setRuns] = useState<Partial<Record<ShadingModel, ModelRun>>>({});
  const [moving, setMoving] = useState(false);
  const [inspected, setInspected] = useState<{ model: ShadingModel; x: number; y: number } | null>(null);
  const callbacks = useRef({ onCompile, onVerdict, onStateChange, onError });
  callbacks.current = { onCompile, onVerdict, onStateChange, onError };

  // The grading config: its scenes, limits, pixel ratio and bindings.
  const wantedConfig = configUrl ?? state.configUrl;
  useEffect(() => {
    if (!wantedConfig) {
      setConfig(null);
      return undefined;
    }
    let current = true;
    loadLabConfig(wantedConfig).then(
      (loaded) => {
        if (!current) return;
        setConfig(loaded);
        setConfigError(null);
        setState((old) => {
          // The scene shown: the state's, unless it is hidden (graded, shown to students after the due date).
          const index =
            loaded.scenes[old.sceneIndex]?.hidden === false
              ? old.sceneIndex
              : Math.max(
                  0,
                  loaded.scenes.findIndex((s) => !s.hidden),
                );
          const models = Object.keys(loaded.models) as ShadingModel[];
          // A model the config grades and the state has no text for starts from its starter.
          const sources = { ...old.sources };
          for (const model of models)
            sources[model] ??= starterSources(old.convention, model) ?? { vertexShader: '', fragmentShader: '' };
          return {
            ...old,
            configUrl: wantedConfig,
            sceneIndex: index,
            scene: sceneFromConfig(loaded, index, old.scene),
            models,
            sources,
          };
        });
      },
      (error: Error) => {
        if (!current) return;
        setConfigError(error.message);
        callbacks.current.onError?.(error);
      },
    );
    return () => {
      current = false;
    };
  }, [wantedConfig]);

  useEffect(() => {
    callbacks.current.onStateChange?.(state);
  }, [state]);

  // The programs handed to the viewports: COMPILE_DELAY_MS after the last change of the text or the bindings.
  const [programs, setPrograms] = useState<Programs>(() => programsOf(state, null, {}));
  const { sources, bindings, models } = state;
  useEffect(() => {
    const timer = setTimeout(
      () => setPrograms((old) => programsOf({ sources, bindings, models }, config?.bindings ?? null, old)),
      COMPILE_DELAY_MS,
    );
    return () => clearTimeout(timer);
  }, [sources, bindings, models, config]);

  const scene = useMemo(() => activeScene(state, config), [state, config]);
  const stableScene = useRef(scene);
  if (JSON.stringify(stableScene.current) !== JSON.stringify(scene)) stableScene.current = scene;
  const shownScene = stableScene.current;
  const pixelRatio = config?.devicePixelRatio ?? 1;
  const tolerances = config?.tolerances ?? DEFAULT_TOLERANCES;

  const onRun = useCallback((model: ShadingModel, update: (run: ModelRun) => ModelRun) => {
    setRuns((old) => {
      const before = old[model] ?? EMPTY_RUN;
      const after = update(before);
      if (after.status !== before.status || after.verdict !== before.verdict) {
        queueMicrotask(() => {
          if (after.status === 'unavailable' && before.status !== 'unavailable') {
            callbacks.current.onCompile?.({
              model,
              ok: false,
              errors: [{ stage: 'link', line: null, message: NO_WEBGL, kind: 'link', name: null, severity: 'error' }],
            });
          }
          if (after.status === 'error' && before.status !== 'error') {
            const error = after.error;
            callbacks.current.onCompile?.({ model, ok: false, errors: error ? describeFailure(error) : [] });
          }
          // Vertex colours are the package's own picture against its own reference: no verdict on the student.
          if (
            after.status === 'ok' &&
            after.verdict &&
            after.verdict !== before.verdict &&
            after.scene?.mode !== 'colors'
          ) {
            if (before.status !== 'ok') callbacks.current.onCompile?.({ model, ok: true, errors: [] });
            const { scene: name, meanError, offFraction, worstError, passed, compared } = after.verdict;
            callbacks.current.onVerdict?.({ model, scene: name, meanError, offFraction, worstError, passed, compared });
          }
        });
      }
      return { ...old, [model]: after };
    });
  }, []);

  const inspection = inspected
    ? inspectLabPixel(inspected.model, inspected.x, inspected.y, runs[inspected.model], references)
    : null;

  const stateRef = useRef(state);
  stateRef.current = state;
  const rotation = useCallback(() => stateRef.current.scene.rotation, []);
  const onPointer = useLabPointer(rotation, setState, setMoving, setInspected);
  const onKey = useCallback((key: string) => turnByKey(key, setState), []);
  const runsRef = useRef(runs);
  runsRef.current = runs;
  useImperativeHandle(
    ref,
    () => ({
      inspect: (model, x, y) => inspectLabPixel(model, x, y, runsRef.current[model], references),
      getState: () => stateRef.current,
      shareLink: (base) => shareLinkOf(stateRef.current, base),
      setState: (partial) => setState((old) => completeLabState({ ...old, ...partial })),
      verdicts: () =>
        Object.fromEntries(
          Object.entries(runsRef.current)
            .filter(([, run]) => run?.verdict)
            .map(([model, run]) => {
              const {
                scene: name,
                meanError,
                offFraction,
                worstError,
                passed,
                compared,
              } = (run as ModelRun).verdict as LabVerdict;
              return [
                model,
                { model: model as ShadingModel, scene: name, meanError, offFraction, worstError, passed, compared },
              ];
            }),
        ),
    }),
    [references],
  );

  // The errors on the students' lines, and the editor's tabs (a tab with an error, or both tabs of a program that did not link, marked).
  const marks = useMemo(() => {
    const all: Record<string, EditorMark[]> = {};
    for (const model of state.models) {
      const run = runs[model];
      if (run?.status !== 'error' || !run.error) continue;
      for (const mark of compileMarks(run.error)) (all[`${model}.${mark.stage}`] ??= []).push(mark);
    }
    return all;
  }, [runs, state.models]);
  const tabs: EditorTab[] = useMemo(
    () =>
      state.models.flatMap((model) =>
        STAGES.map((stage) => ({
          id: `${model}.${stage}`,
          label: `${SHADING_MODEL_LABELS[model]} · ${stage}`,
          text: state.sources[model]?.[key(stage)] ?? '',
          failed:
            runs[model]?.status === 'error' &&
            ((marks[`${model}.${stage}`]?.length ?? 0) > 0 ||
              !(marks[`${model}.vertex`] || marks[`${model}.fragment`])),
        })),
      ),
    [state.models, state.sources, runs, marks],
  );
  const onChange = useCallback((id: string, text: string) => {
    const [model, stage] = id.split('.') as [ShadingModel, 'vertex' | 'fragment'];
    setState((old) => {
      const sources = old.sources[model] ?? { vertexShader: '', fragmentShader: '' };
      if (sources[key(stage)] === text) return old;
      return { ...old, sources: { ...old.sources, [model]: { ...sources, [key(stage)]: text } } };
    });
  }, []);
  const onBindings = useCallback((bindings: LabState['bindings']) => setState((old) => ({ ...old, bindings })), []);
  const failures = state.models.filter((model) => runs[model]?.status === 'error');
  const verdictWords = state.models.map((model) => {
    const run = runs[model];
    return run?.status === 'ok' && run.verdict && run.scene?.mode !== 'colors'
      ? `${SHADING_MODEL_LABELS[model]} ${run.verdict.passed ? 'passes' : 'fails'}${run.diagnosis ? `: looks like ${run.diagnosis.mistake.description}` : ''}.`
      : '';
  });
  const announcement = [
    ...verdictWords.filter(Boolean),
    ...failures.map(
      (model) =>
        `${SHADING_MODEL_LABELS[model]}: ${(runs[model]?.error?.message ?? '').split('\n').slice(0, 3).join(' ')}`,
    ),
  ].join('\n');

  return (
    <div
      className={['sv-lab', className].filter(Boolean).join(' ')}
      style={style}
      data-shading-lab=""
      data-lab-ready={
        state.models.every(
          (m) => runs[m]?.status === 'ok' || runs[m]?.status === 'error' || runs[m]?.status === 'unavailable',
        )
          ? 'true'
          : 'false'
      }
    >
      <style>{LAB_CSS}</style>
      <div className="sv-lab-main">
        <LabSceneControls state={state} config={config} onChange={setState} />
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
        {state.models.map((model) => {
          const program = programs[model];
          return program ? (
            <LabModel
              key={model}
              model={model}
              program={program}
              scene={shownScene}
              pixelRatio={pixelRatio}
              references={references}
              tolerances={tolerances}
              moving={moving}
              run={runs[model] ?? EMPTY_RUN}
              onRun={onRun}
              onPointer={onPointer}
              onKey={onKey}
            />
          ) : null;
        })}
        <LabInspector inspection={inspection} />
      </div>
      <div className="sv-lab-side">
        <LabHandIn
          state={state}
          files={config?.models ?? {}}
          onOpen={(change) => setState((old) => ({ ...old, ...change }))}
        />
        <LabStarters
          convention={state.convention}
          onChoose={(convention) =>
            setState((old) => ({
              ...defaultLabState(convention, old.models),
              scene: old.scene,
              configUrl: old.configUrl,
              sceneIndex: old.sceneIndex,
              tab: old.tab,
            }))
          }
        />
        <Suspense fallback={<p role="status">Loading the editor…</p>}>
          <LabEditorView
            tabs={tabs}
            active={state.tab}
            onTab={(tab) => setState((old) => ({ ...old, tab }))}
            onChange={onChange}
            marks={marks}
          />
        </Suspense>
        <LabBindings models={state.models} programs={programs} bindings={state.bindings} onChange={onBindings} />
        {failures.length > 0 && (
          <pre className="sv-lab-errors" data-lab-errors="">
            {failures.map((model) => runs[model]?.error?.message ?? '').join('\n\n')}
          </pre>
        )}
        <p className="sv-lab-visually-hidden" aria-live="polite" role="status" data-lab-announce="">
          {announcement}
        </p>
      </div>
    </div>
  );
}
