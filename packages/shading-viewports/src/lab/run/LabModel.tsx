import {
  useCallback,
  useEffect,
  useLayoutEffect,
  useRef,
  type KeyboardEvent,
  type PointerEvent as ReactPointerEvent,
} from 'react';
import { CAPTURE_EVENT, type CaptureRequest } from '../../core/captureEvent';
import { ShadingViewports, type ShaderCompileError, type StudentProgram } from '../../index';
import { SHADING_MODEL_LABELS, type ShadingModel } from '../../models/shadingModels';
import type { ReferenceFrame } from '../../reference/referenceTypes';
import { sceneKey, sceneProps, type ActiveScene } from '../scene/labScene';
import type { LabReferences } from './labReferences';
import { diagnose, sceneVerdict, type RgbaImage, type SceneVerdict, type Tolerances } from '../../grading';
import type { Diagnosis } from '../../diagnosis/Diagnosis';

/** Which of a model's pictures a pointer is on. */
export type PictureKind = 'student' | 'reference' | 'difference';

/** What the lab knows of one model's program now. */
export interface ModelRun {
  /** `compiling` from new text until its picture or its error is shown; `unavailable` without WebGL (nothing of the student's can run). */
  status: 'compiling' | 'ok' | 'error' | 'unavailable';
  error: ShaderCompileError | null;
  /** The last good picture of the student's program and the verdict on it (kept, marked out of date, after an error). */
  pixels: RgbaImage | null;
  frame: ReferenceFrame | null;
  verdict: SceneVerdict | null;
  /** The picture is of an older program or scene than the one shown now. */
  stale: boolean;
  /** The scene the verdict is for (its key), and the scene itself. */
  sceneKey: string | null;
  scene: ActiveScene | null;
  /** For a failing verdict, the catalogued mistake the picture clearly matches (the grader's diagnosis), once found; null when none does. */
  diagnosis: Diagnosis | null;
}

export const EMPTY_RUN: ModelRun = {
  status: 'compiling',
  error: null,
  pixels: null,
  frame: null,
  verdict: null,
  stale: false,
  sceneKey: null,
  scene: null,
  diagnosis: null,
};

export interface LabModelProps {
  model: ShadingModel;
  program: StudentProgram;
  scene: ActiveScene;
  /** Device pixels per CSS pixel of the student's canvas (the grading config's `devicePixelRatio`, 1 by default). */
  pixelRatio: number;
  references: LabReferences;
  tolerances: Tolerances;
  /** True while the scene is being turned: no verdict until it stops. */
  moving: boolean;
  run: ModelRun;
  onRun: (model: ShadingModel, update: (run: ModelRun) => ModelRun) => void;
  onPointer: (
    model: ShadingModel,
    kind: PictureKind,
    event: ReactPointerEvent<HTMLElement>,
    size: { width: number; height: number },
  ) => void;
  /** A key pressed on a focused picture (the arrows turn the mesh); true when it was used. */
  onKey: (key: string) => boolean;
}

function paint(canvas: HTMLCanvasElement | null, width: number, height: number, data: ArrayLike<number> | null): void {
  if (!canvas) return;
  if (!data) {
    canvas.getContext('2d')?.clearRect(0, 0, canvas.width, canvas.height);
    return;
  }
  if (canvas.width !== width) canvas.width = width;
  if (canvas.height !== height) canvas.height = height;
  const image = new ImageData(width, height);
  image.data.set(data);
  canvas.getContext('2d')?.putImageData(image, 0, 0);
}

const pct = (fraction: number) => `${(100 * fraction).toFixed(2)} %`;

/**
 * One model's row of the lab: the student's program drawn live by `<ShadingViewports>` (its last good picture kept
 * over it, marked out of date, while the new text fails), the reference renderer's frame of the same scene and size,
 * the difference heat map, and the verdict in the grading CLI's numbers.
 */
export function LabModel({
  model,
  program,
  scene,
  pixelRatio,
  references,
  tolerances,
  moving,
  run,
  onRun,
  onPointer,
  onKey,
}: LabModelProps) {
  const live = useRef<HTMLDivElement>(null);
  const lastGood = useRef<HTMLCanvasElement>(null);
  const reference = useRef<HTMLCanvasElement>(null);
  const difference = useRef<HTMLCanvasElement>(null);
  const failed = useRef<StudentProgram | null>(null);
  const latest = useRef({ scene, program, tolerances, moving, pixelRatio });
  latest.current = { scene, program, tolerances, moving, pixelRatio };
  const label = SHADING_MODEL_LABELS[model];

  // New text: compiling, the old picture out of date until the new one is shown.
  useLayoutEffect(() => {
    onRun(model, (old) => ({ ...old, status: 'compiling', stale: old.pixels !== null }));
  }, [program, model, onRun]);

  const canvasSize = () => {
    const canvas = live.current?.querySelector(`[data-shading="${model}"] canvas`) as HTMLCanvasElement | null;
    return canvas && canvas.width > 0
      ? { width: canvas.width, height: canvas.height }
      : { width: Math.floor(scene.width * pixelRatio), height: Math.floor(scene.height * pixelRatio) };
  };

  // The reference of the scene shown, as soon as the scene is known (before the student's program has drawn).
  useEffect(() => {
    let current = true;
    const ratio = Math.min(window.devicePixelRatio || 1, pixelRatio);
    const { width, height } = { width: Math.floor(scene.width * ratio), height: Math.floor(scene.height * ratio) };
    references.frame(scene, model, width, height).then(
      (frame) => current && paint(reference.current, frame.width, frame.height, frame.pixels),
      () => undefined,
    );
    return () => {
      current = false;
    };
  }, [scene, model, pixelRatio, references]);

  // Which catalogued mistake a failing picture matches, as the grading CLI names it (its frames drawn once per scene).
  const findMistake = useCallback(
    (pixels: RgbaImage, shown: ActiveScene, verdict: SceneVerdict) => {
      if (latest.current.scene !== shown) return;
      const geometry = references.loaded(shown.mesh);
      if (!geometry) return;
      const found = diagnose(pixels, references.options(shown, geometry), model, {
        render: references.renderer(shown),
      });
      onRun(model, (old) => (old.verdict === verdict ? { ...old, diagnosis: found } : old));
    },
    [model, references, onRun],
  );

  // The verdict on what the student's canvas shows: once the component says it shows the props (onReady), and after a
  // change of size alone (which redraws without a new "ready"), once the canvas has its new size.
  const judge = useCallback(
    (tries = 0) => {
      const root = live.current;
      if (!root || latest.current.moving) return;
      // A program that failed draws nothing: onError says what failed (its message may not be on the page yet).
      if (
        failed.current === latest.current.program ||
        root.querySelector(`[data-shading="${model}"] [data-shading-error]`)
      )
        return;
      const canvas = root.querySelector(`[data-shading="${model}"] canvas`) as HTMLCanvasElement | null;
      const figure = root.querySelector('[data-shading-viewports]');
      if (!canvas || figure?.getAttribute('data-ready') !== 'true') return; // onReady comes
      // Without WebGL the component draws the reference on the CPU: that is not the student's program, and gets no verdict.
      if (figure.getAttribute('data-renderer') === 'cpu') {
        onRun(model, (old) => (old.status === 'unavailable' ? old : { ...EMPTY_RUN, status: 'unavailable' }));
        return;
      }
      const box = (canvas.parentElement as HTMLElement).getBoundingClientRect();
      const ratio = Math.min(window.devicePixelRatio || 1, latest.current.pixelRatio);
      if (canvas.width !== Math.floor(box.width * ratio) || canvas.height !== Math.floor(box.height * ratio)) {
        if (tries < 60) requestAnimationFrame(() => judge(tries + 1));
        return;
      }
      const request: CaptureRequest = {};
      canvas.dispatchEvent(new CustomEvent(CAPTURE_EVENT, { detail: request }));
      const result = request.result;
      if (!result || typeof result === 'string') return;
      const pixels: RgbaImage = {
        width: result.width,
        height: result.height,
        data: new Uint8Array(result.data.buffer.slice(0)),
      };
      const { scene: shown, program: drawn, tolerances: limits } = latest.current;
      references.frame(shown, model, pixels.width, pixels.height).then(
        (frame) => {
          // A newer program or scene has been handed in since: its own frame will come.
          if (latest.current.program !== drawn || latest.current.scene !== shown || failed.current === drawn) return;
          const verdict = sceneVerdict(model, shown.name, pixels, frame, limits);
          paint(reference.current, frame.width, frame.height, frame.pixels);
          paint(difference.current, frame.width, frame.height, verdict.difference);
          paint(lastGood.current, pixels.width, pixels.height, pixels.data);
          onRun(model, () => ({
            status: 'ok',
            error: null,
            pixels,
            frame,
            verdict,
            stale: false,
            sceneKey: sceneKey(shown, model, pixels.width, pixels.height),
            scene: shown,
            diagnosis: null,
          }));
          if (!verdict.passed && shown.mode !== 'colors') setTimeout(() => findMistake(pixels, shown, verdict), 0);
        },
        () => undefined,
      );
    },
    [model, references, onRun, findMistake],
  );
  const onReady = useCallback(() => judge(), [judge]);
  useEffect(() => {
    const frame = requestAnimationFrame(() => judge());
    return () => cancelAnimationFrame(frame);
  }, [scene.width, scene.height, moving, judge]);

  const onError = useCallback(
    (error: Error) => {
      const failure = error as ShaderCompileError;
      if (failure.model !== model) return;
      failed.current = latest.current.program;
      onRun(model, (old) => ({ ...old, status: 'error', error: failure, stale: old.pixels !== null }));
    },
    [model, onRun],
  );

  const size = { width: scene.width, height: scene.height };
  const pointer = (kind: PictureKind) => ({
    onPointerDown: (event: ReactPointerEvent<HTMLElement>) => onPointer(model, kind, event, canvasSize()),
    onPointerMove: (event: ReactPointerEvent<HTMLElement>) => onPointer(model, kind, event, canvasSize()),
    onPointerUp: (event: ReactPointerEvent<HTMLElement>) => onPointer(model, kind, event, canvasSize()),
    onPointerCancel: (event: ReactPointerEvent<HTMLElement>) => onPointer(model, kind, event, canvasSize()),
    onKeyDown: (event: KeyboardEvent<HTMLElement>) => {
      if (onKey(event.key)) event.preventDefault();
    },
    tabIndex: 0,
  });
  const verdict = run.verdict;
  const showLastGood = run.stale && run.pixels !== null;

  return (
    <section className="sv-lab-model" data-lab-model={model} aria-label={`${label} shading`}>
      <h3 className="sv-lab-model-title">
        {label}
        <span
          className="sv-lab-verdict"
          data-lab-verdict={verdict ? (verdict.passed ? 'pass' : 'fail') : 'none'}
          data-lab-status={run.status}
          data-lab-verdict-scene={verdict?.scene ?? ''}
        >
          {run.status === 'unavailable'
            ? 'no WebGL here: your shaders cannot run'
            : scene.mode === 'colors'
              ? 'vertex colours: nothing of yours is drawn, no verdict'
              : run.status === 'error'
                ? 'does not compile'
                : verdict
                  ? verdict.passed
                    ? 'pass'
                    : 'fail'
                  : 'drawing…'}
          {run.stale && run.status !== 'error' ? ' (updating)' : ''}
        </span>
      </h3>
      <div className="sv-lab-pictures">
        <figure className="sv-lab-figure">
          <div className="sv-lab-picture" style={size} data-lab-picture="student">
            <div className="sv-lab-live" ref={live} inert data-shading-draw-offscreen="">
              <ShadingViewports
                mesh={scene.mesh}
                models={[model]}
                shaders={{ [model]: program }}
                controls={false}
                antialias={false}
                pixelRatio={pixelRatio}
                {...sceneProps(scene)}
                style={{ width: '100%', height: '100%' }}
                onReady={onReady}
                onError={onError}
              />
            </div>
            <canvas ref={lastGood} className="sv-lab-last-good" hidden={!showLastGood} aria-hidden="true" />
            {showLastGood && (
              <span className="sv-lab-badge" data-lab-stale="">
                out of date
              </span>
            )}
            <div
              className="sv-lab-pointer"
              {...pointer('student')}
              role="img"
              aria-label={`Your ${label} picture: drag or arrow keys to turn the mesh, point to inspect a pixel`}
            />
          </div>
          <figcaption>yours</figcaption>
        </figure>
        <figure className="sv-lab-figure">
          <div className="sv-lab-picture" style={size} data-lab-picture="reference">
            <canvas ref={reference} className="sv-lab-canvas" />
            <div
              className="sv-lab-pointer"
              {...pointer('reference')}
              role="img"
              aria-label={`The reference ${label} picture`}
            />
          </div>
          <figcaption>reference</figcaption>
        </figure>
        <figure className="sv-lab-figure">
          <div className="sv-lab-picture" style={size} data-lab-picture="difference">
            <canvas ref={difference} className="sv-lab-canvas" hidden={!verdict} />
            <div
              className="sv-lab-pointer"
              {...pointer('difference')}
              role="img"
              aria-label={`Difference of your ${label} picture from the reference: black where equal, brighter with the error, red more than ${tolerances.tolerance} levels off, blue not compared`}
            />
          </div>
          <figcaption>difference</figcaption>
        </figure>
      </div>
      <p className="sv-lab-numbers" data-lab-numbers="">
        {verdict && scene.mode === 'colors' ? 'the GPU’s blend against the reference’s: ' : ''}
        {verdict && run.stale ? 'the last good picture: ' : ''}
        {verdict
          ? `mean error ${verdict.meanError.toFixed(3)} levels (at most ${tolerances.maxMeanError}) · ${pct(verdict.offFraction)} of ${verdict.compared} pixels more than ${tolerances.tolerance} levels off (at most ${pct(tolerances.maxOffFraction)}) · worst ${verdict.worstError}${verdict.passed ? '' : ` — ${verdict.failures.join('; ')}`}`
          : 'no verdict yet'}
      </p>
      {run.diagnosis && !run.stale && (
        <p className="sv-lab-diagnosis" data-lab-diagnosis={run.diagnosis.mistake.id}>
          Looks like: {run.diagnosis.mistake.description} (your picture is {run.diagnosis.mistakeMean.toFixed(1)} levels
          from that mistake, {run.diagnosis.correctMean.toFixed(1)} from the correct shading)
        </p>
      )}
    </section>
  );
}
