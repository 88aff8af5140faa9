import { answerCaptures } from '../answerCaptures';
import { hasVertexColors } from '../../mesh/modes/vertexColors';
import { renderReferenceFrame } from '../../reference/renderReferenceFrame';
import type { ReferenceOptions } from '../../reference/referenceTypes';
import type { ShadingModel } from '../../models/shadingModels';
import type { ShadingState, ShadingStore } from '../../store/createShadingStore';
import type { ViewTarget } from '../ViewTarget';

/** What a viewport drawn on the CPU needs. */
export interface CpuViewOptions {
  target: ViewTarget;
  store: ShadingStore;
  model: ShadingModel;
  slot: number;
  onDrawn: (slot: number, version: number) => void;
}

/** While turning, the picture is drawn at this fraction of the canvas's resolution; the full picture follows when still. */
const MOVING_SCALE = 0.4;
/** How long a view must be still before its full picture is drawn. */
const STILL_MS = 150;

/**
 * The reference renderer's options for what the store shows in `slot`; null without a mesh, or in colours mode for a
 * mesh without colours (the component's box says why).
 */
function referenceOptions(
  state: ShadingState,
  model: ShadingModel,
  slot: number,
  width: number,
  height: number,
): ReferenceOptions | null {
  if (!state.mesh) return null;
  const colors = state.mode === 'colors';
  if (colors && !hasVertexColors(state.mesh.geometry)) return null;
  const q = state.rotations[slot];
  return {
    geometry: state.mesh.geometry,
    model,
    width,
    height,
    light: { position: state.light.position, color: state.light.color },
    material: {
      ambient: state.material.ambient,
      diffuse: state.material.diffuse,
      specular: state.material.specular,
      shininess: state.material.shininess,
    },
    zoom: state.zoom,
    scale: state.scale,
    normalMatrix: state.normalMatrix,
    background: state.background,
    rotation: q ? [q.x, q.y, q.z, q.w] : [0, 0, 0, 1],
    ...(colors ? { mode: 'colors' as const } : {}),
  };
}

/**
 * Draws one viewport with the software reference renderer, for a page without WebGL: the same picture the GPU would
 * draw (triangles, and colours mode; no debug views, lines or points; a student program cannot run, so its viewport shows the
 * background). A change of the props draws the full picture; a turn (drag, keys) draws at a reduced resolution at
 * once and the full picture once the view is still. Returns the function that stops it.
 */
export function startCpuView({ target, store, model, slot, onDrawn }: CpuViewOptions): () => void {
  const scratch = document.createElement('canvas');
  // The picture of a canvas that shows transferred bitmaps is made here first (one for the view's life).
  let transferred: OffscreenCanvas | null = null;
  let stillTimer = 0;
  let queued = false;
  let coarse = false;

  /**
   * What the viewport shows at `width` × `height` pixels, RGBA, top row first: the reference picture, or the background
   * alone where no mesh is loaded yet or a student program would draw (GLSL cannot run here).
   */
  const picture = (state: ShadingState, width: number, height: number): Uint8ClampedArray<ArrayBuffer> => {
    const options = referenceOptions(state, model, slot, width, height);
    if (options && (options.mode === 'colors' || !state.studentShaders[model]))
      return new Uint8ClampedArray(renderReferenceFrame(options).pixels);
    const data = new Uint8ClampedArray(width * height * 4);
    const colour = [...state.background.map((c) => Math.round(c * 255)), 255];
    for (let i = 0; i < width * height; i++) data.set(colour, 4 * i);
    return data;
  };

  const draw = (reduced: boolean) => {
    const state = store.getState();
    const { width, height } = target;
    if (width <= 0 || height <= 0) return;
    // A canvas the GPU renderer drew before its context was lost for good shows transferred bitmaps: the picture is
    // made on an OffscreenCanvas and transferred too.
    const own = target.canvas.getContext('2d');
    const bitmaps = own ? null : target.canvas.getContext('bitmaprenderer');
    const offscreen =
      bitmaps && typeof OffscreenCanvas === 'function' ? (transferred ??= new OffscreenCanvas(width, height)) : null;
    if (offscreen && (offscreen.width !== width || offscreen.height !== height)) {
      offscreen.width = width;
      offscreen.height = height;
    }
    const context = own ?? offscreen?.getContext('2d');
    if (!context) return;
    const w = reduced ? Math.max(1, Math.round(width * MOVING_SCALE)) : width;
    const h = reduced ? Math.max(1, Math.round(height * MOVING_SCALE)) : height;
    const image = new ImageData(picture(state, w, h), w, h);
    context.globalCompositeOperation = 'copy';
    if (reduced) {
      scratch.width = w;
      scratch.height = h;
      scratch.getContext('2d')?.putImageData(image, 0, 0);
      context.imageSmoothingEnabled = true;
      context.drawImage(scratch, 0, 0, w, h, 0, 0, width, height);
    } else {
      context.putImageData(image, 0, 0);
    }
    if (offscreen && bitmaps) bitmaps.transferFromImageBitmap(offscreen.transferToImageBitmap());
    target.drawn();
    if (state.mesh && !state.meshPending) onDrawn(slot, state.version);
  };

  // A view inside [data-shading-draw-offscreen] (the shader lab) draws off screen too, as on the GPU (ViewportScene).
  const drawsOffscreen = target.canvas.closest('[data-shading-draw-offscreen]') !== null;
  // One frame a task, as the GPU renderer does: every change of one event is drawn together.
  const request = () => {
    if (queued) return;
    queued = true;
    queueMicrotask(() => {
      queued = false;
      if (!target.needsDraw && !(drawsOffscreen && target.stale && target.width > 0 && target.height > 0)) return;
      draw(coarse);
      if (coarse) {
        window.clearTimeout(stillTimer);
        stillTimer = window.setTimeout(() => {
          coarse = false;
          target.requestDraw();
        }, STILL_MS);
      }
    });
  };
  // The picture at `scale` times the canvas's resolution, for the export and for readViewportPixels (capture event).
  const capture = (scale: number) => {
    const width = Math.max(1, Math.round(target.width * scale));
    const height = Math.max(1, Math.round(target.height * scale));
    return { width, height, data: picture(store.getState(), width, height), pixelRatio: target.pixelRatio * scale };
  };
  const stopCaptures = answerCaptures(target.canvas, store, slot, capture);
  const detach = target.attach(request);
  const unsubscribe = store.subscribe((state, previous) => {
    if (state.version === previous.version) return;
    // Only the rotations changed: a turn, drawn coarse while it lasts.
    const changed = (Object.keys(state) as (keyof ShadingState)[]).filter(
      (key) => key !== 'version' && state[key] !== previous[key],
    );
    coarse = changed.length > 0 && changed.every((key) => key === 'rotations');
    target.requestDraw();
  });
  return () => {
    window.clearTimeout(stillTimer);
    stopCaptures();
    unsubscribe();
    detach();
  };
}
