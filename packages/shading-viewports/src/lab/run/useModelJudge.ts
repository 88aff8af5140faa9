import { useCallback, useEffect, useLayoutEffect, useRef } from 'react';
import { CAPTURE_EVENT, type CaptureRequest } from '../../core/captureEvent';
import type { ShaderCompileError, StudentProgram } from '../../index';
import type { ShadingModel } from '../../models/shadingModels';
import { sceneKey, type ActiveScene } from '../scene/labScene';
import type { LabReferences } from './labReferences';
import {
  describeDifference,
  diagnose,
  sceneVerdict,
  type RgbaImage,
  type SceneVerdict,
  type Tolerances,
} from '../../grading';
import { EMPTY_RUN, type ModelRun } from './ModelRun';
import { compileWarnings } from './compileWarnings';
import { paintCanvas } from './paintCanvas';

/** What one model's row judges with. */
export interface ModelJudgeInputs {
  model: ShadingModel;
  program: StudentProgram;
  scene: ActiveScene;
  /** Device pixels per CSS pixel of the student's canvas (the grading config's `devicePixelRatio`, 1 by default). */
  pixelRatio: number;
  references: LabReferences;
  tolerances: Tolerances;
  /** True while the scene is being turned: no verdict until it stops. */
  moving: boolean;
  onRun: (model: ShadingModel, update: (run: ModelRun) => ModelRun) => void;
}

/**
 * One model's judging: the reference of the scene shown as soon as it is known; the verdict on what the student's
 * canvas shows once the component says it shows the props (`onReady`), and after a change of size alone (which
 * redraws without a new "ready") once the canvas has its new size; the catalogued mistake a failing picture matches;
 * `onError` for a program that fails. The canvases are painted through the refs returned.
 */
export function useModelJudge({
  model,
  program,
  scene,
  pixelRatio,
  references,
  tolerances,
  moving,
  onRun,
}: ModelJudgeInputs) {
  const live = useRef<HTMLDivElement>(null);
  const lastGood = useRef<HTMLCanvasElement>(null);
  const reference = useRef<HTMLCanvasElement>(null);
  const difference = useRef<HTMLCanvasElement>(null);
  const failed = useRef<StudentProgram | null>(null);
  const latest = useRef({ scene, program, tolerances, moving, pixelRatio });
  latest.current = { scene, program, tolerances, moving, pixelRatio };

  // New text: compiling, the old picture out of date until the new one is shown.
  useLayoutEffect(() => {
    onRun(model, (old) => ({ ...old, status: 'compiling', stale: old.pixels !== null }));
  }, [program, model, onRun]);

  useEffect(() => {
    let current = true;
    const ratio = Math.min(window.devicePixelRatio || 1, pixelRatio);
    const { width, height } = { width: Math.floor(scene.width * ratio), height: Math.floor(scene.height * ratio) };
    references.frame(scene, model, width, height).then(
      (frame) => current && paintCanvas(reference.current, frame.width, frame.height, frame.pixels),
      () => undefined,
    );
    return () => {
      current = false;
    };
  }, [scene, model, pixelRatio, references]);

  // Which catalogued mistake a failing picture matches, as the grading CLI names it (its frames drawn once per scene),
  // or what differs where none is proved.
  const findMistake = useCallback(
    (pixels: RgbaImage, shown: ActiveScene, verdict: SceneVerdict) => {
      if (latest.current.scene !== shown) return;
      const geometry = references.loaded(shown.mesh);
      if (!geometry) return;
      const options = references.options(shown, geometry);
      const render = references.renderer(shown);
      const found = diagnose(pixels, options, model, { render });
      // No line proved: what differs, in the words the CLI adds to its failures.
      const difference = found ? null : describeDifference(pixels, options, model, { render });
      onRun(model, (old) => (old.verdict === verdict ? { ...old, diagnosis: found, difference } : old));
    },
    [model, references, onRun],
  );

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
          paintCanvas(reference.current, frame.width, frame.height, frame.pixels);
          paintCanvas(difference.current, frame.width, frame.height, verdict.difference);
          paintCanvas(lastGood.current, pixels.width, pixels.height, pixels.data);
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
            difference: null,
            warnings: compileWarnings(drawn),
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

  return { live, lastGood, reference, difference, onReady, onError };
}
