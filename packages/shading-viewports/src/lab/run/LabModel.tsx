import type { KeyboardEvent, PointerEvent as ReactPointerEvent, ReactNode } from 'react';
import { ShadingViewports, type StudentProgram } from '../../index';
import { SHADING_MODEL_LABELS, type ShadingModel } from '../../models/shadingModels';
import { sceneProps, type ActiveScene } from '../scene/labScene';
import type { PictureKind } from '../scene/useLabPointer';
import type { LabReferences } from './labReferences';
import type { Tolerances } from '../../grading';
import { HeatLegend } from './HeatLegend';
import { LabPicture } from './LabPicture';
import type { ModelRun } from './ModelRun';
import { useModelJudge } from './useModelJudge';
import { useStableScene } from './useStableScene';
import { verdictText } from './verdictText';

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
  /** A key pressed on a focused picture of canvases of `size` (the inspector's cursor, or a turn); true when it was used. */
  onKey: (model: ShadingModel, event: KeyboardEvent<HTMLElement>, size: { width: number; height: number }) => boolean;
  /** The inspected pixel, when it is on this model's pictures. */
  cursor: { x: number; y: number; pinned: boolean } | null;
  /** Shown beside the pictures (the inspector, on the model it inspects). */
  children?: ReactNode;
}

const HOW =
  'arrow keys move the inspector’s cursor (Ctrl: 10 pixels), Enter pins it; Shift and the arrow keys, or a drag, turn the mesh';

/**
 * One model's row of the lab: the student's program drawn live by `<ShadingViewports>` (its last good picture kept
 * over it, marked out of date, while the new text fails), the reference renderer's frame of the same scene and size,
 * the difference heat map, and the verdict in the grading CLI's numbers (judged by useModelJudge).
 */
export function LabModel(props: LabModelProps) {
  const { model, program, pixelRatio, tolerances, run, onPointer, onKey, cursor, children } = props;
  const scene = useStableScene(props.scene, model);
  const { live, lastGood, reference, difference, onReady, onError } = useModelJudge({ ...props, scene });
  const label = SHADING_MODEL_LABELS[model];

  const canvasSize = () => {
    const canvas = live.current?.querySelector(`[data-shading="${model}"] canvas`) as HTMLCanvasElement | null;
    return canvas && canvas.width > 0
      ? { width: canvas.width, height: canvas.height }
      : { width: Math.floor(scene.width * pixelRatio), height: Math.floor(scene.height * pixelRatio) };
  };

  const size = { width: scene.width, height: scene.height };
  const pointer = (kind: PictureKind) => ({
    onPointerDown: (event: ReactPointerEvent<HTMLElement>) => onPointer(model, kind, event, canvasSize()),
    onPointerMove: (event: ReactPointerEvent<HTMLElement>) => onPointer(model, kind, event, canvasSize()),
    onPointerUp: (event: ReactPointerEvent<HTMLElement>) => onPointer(model, kind, event, canvasSize()),
    onPointerCancel: (event: ReactPointerEvent<HTMLElement>) => onPointer(model, kind, event, canvasSize()),
    onKeyDown: (event: KeyboardEvent<HTMLElement>) => {
      if (onKey(model, event, canvasSize())) event.preventDefault();
    },
    tabIndex: 0,
  });
  const verdict = run.verdict;
  const text = verdictText(run, scene, tolerances);
  const showLastGood = run.stale && run.pixels !== null;
  const marker = cursor ? { ...cursor, size: canvasSize() } : null;

  return (
    <section className="sv-lab-model" data-lab-model={model} aria-label={`${label} shading`}>
      <div className="sv-lab-model-head">
        <h3 className="sv-lab-model-title">
          {label}
          <span
            className="sv-lab-verdict"
            data-lab-verdict={text.verdict}
            data-lab-status={run.status}
            data-lab-verdict-scene={verdict?.scene ?? ''}
          >
            {text.word}
            {run.stale && run.status !== 'error' ? ' (updating)' : ''}
          </span>
        </h3>
        <p className="sv-lab-numbers" data-lab-numbers="">
          {text.numbers}
          {text.why ? ` — ${text.why}` : ''}
        </p>
        {run.diagnosis && !run.stale && (
          <p className="sv-lab-diagnosis" data-lab-diagnosis={run.diagnosis.mistake.id}>
            Looks like: {run.diagnosis.mistake.description} (your picture is {run.diagnosis.mistakeMean.toFixed(1)}{' '}
            levels from that mistake, {run.diagnosis.correctMean.toFixed(1)} from the correct shading)
          </p>
        )}
      </div>
      <div className="sv-lab-model-body">
        <div className="sv-lab-pictures">
          <LabPicture
            kind="student"
            caption="yours"
            name={`Your ${label} picture: ${HOW}`}
            size={size}
            surface={pointer('student')}
            cursor={marker}
          >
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
          </LabPicture>
          <LabPicture
            kind="reference"
            caption="reference"
            name={`The reference ${label} picture: ${HOW}`}
            size={size}
            surface={pointer('reference')}
            cursor={marker}
          >
            <canvas ref={reference} className="sv-lab-canvas" />
          </LabPicture>
          <LabPicture
            kind="difference"
            caption="difference"
            name={`Difference of your ${label} picture from the reference: black where equal, brighter with the error, red more than ${tolerances.tolerance} levels off, dark blue not compared; ${HOW}`}
            size={size}
            surface={pointer('difference')}
            cursor={marker}
            after={<HeatLegend tolerance={tolerances.tolerance} />}
          >
            <canvas ref={difference} className="sv-lab-canvas" hidden={!verdict} />
          </LabPicture>
        </div>
        {children}
      </div>
    </section>
  );
}
