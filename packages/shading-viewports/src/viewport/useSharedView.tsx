import { useLayoutEffect, useMemo, useRef, useState, type ReactNode, type RefObject } from 'react';
import { PerspectiveCamera, Scene } from 'three';
import { CAMERA } from '../core/viewConstants';
import type { ShadingModel } from '../models/shadingModels';
import type { ShadingStore } from '../store/createShadingStore';
import { layoutSize } from './layoutSize';
import { onFirstUse } from '../core/onFirstUse';
import { ViewTarget } from './ViewTarget';

type Renderer = typeof import('./renderer');
// The renderer's code, loaded once a page: when the first viewport mounts, or before, once the page is idle after the
// package has loaded (three's renderer and r3f are then read before a figure needs them, as an app that imports three
// itself has them; a page that never shows a figure fetches them too, in idle time; a browser without
// requestIdleCallback, at the first mount).
const renderer = onFirstUse(() => import('./renderer'));
globalThis.requestIdleCallback?.(() => renderer.load().catch(() => {}));
// Drawing on the CPU (no WebGL): the reference renderer's code, loaded only on such a page.
const cpuRenderer = onFirstUse(() => import('./cpu/startCpuView'));

/** What a viewport brings to the page's shared renderer. */
export interface SharedViewOptions {
  cellRef: RefObject<HTMLDivElement | null>;
  canvasRef: RefObject<HTMLCanvasElement | null>;
  antialias: boolean;
  pixelRatio: number;
  model: ShadingModel;
  slot: number;
  store: ShadingStore;
  onDrawn: (slot: number, version: number) => void;
  /** True when the page has no GPU renderer: the view is drawn on the CPU. */
  cpu: boolean;
}

/**
 * Makes the viewport's canvas a view of the page's shared renderer: sizes it from its cell, says whether it is on
 * screen, loads the renderer's code (once a page) and registers the view's scene with the context of its
 * antialiasing until the cell goes. Returns the sentence to show when the renderer's code could not be loaded.
 */
export function useSharedView({
  cellRef,
  canvasRef,
  antialias,
  pixelRatio,
  model,
  slot,
  store,
  onDrawn,
  cpu,
}: SharedViewOptions): string | null {
  // The canvas this viewport shows, filled by the page's shared renderer (transferred bitmaps, or copies); made with
  // the cell, kept for its life.
  const [target, setTarget] = useState<ViewTarget | null>(null);
  const [drawing, setDrawing] = useState<Renderer | null>(renderer.loaded);
  const [drawingFailed, setDrawingFailed] = useState<string | null>(null);
  useLayoutEffect(() => {
    if (drawing || cpu) return;
    let mounted = true;
    renderer.load().then(
      (module) => mounted && setDrawing(module),
      (error: unknown) => {
        // A chunk that cannot be fetched (offline, a server that does not serve it): said where the picture would be.
        const message = `shading-viewports could not load its renderer: ${error instanceof Error ? error.message : String(error)}`;
        console.error(message);
        if (mounted) setDrawingFailed(message);
      },
    );
    return () => {
      mounted = false;
    };
  }, [drawing, cpu]);

  // Without WebGL, the view draws itself on the CPU with the reference renderer.
  useLayoutEffect(() => {
    if (!cpu || !target) return;
    let stop: (() => void) | null = null;
    let mounted = true;
    cpuRenderer.load().then(
      ({ startCpuView }) => {
        if (mounted) stop = startCpuView({ target, store, model, slot, onDrawn });
      },
      (error: unknown) =>
        mounted &&
        setDrawingFailed(
          `shading-viewports could not load its CPU renderer: ${error instanceof Error ? error.message : String(error)}`,
        ),
    );
    return () => {
      mounted = false;
      stop?.();
    };
  }, [cpu, target, store, model, slot, onDrawn]);
  const [view] = useState(() => {
    const camera = new PerspectiveCamera(CAMERA.fov, 1, CAMERA.near, CAMERA.far);
    camera.position.set(0, 0, CAMERA.distance);
    return { scene: new Scene(), camera };
  });

  // A layout effect: a cell already on screen is sized, registered and drawn at the next frame, before any paint of
  // an empty box.
  useLayoutEffect(() => {
    const cell = cellRef.current;
    const canvas = canvasRef.current;
    if (!cell || !canvas) return;
    const next = new ViewTarget(canvas);
    // The canvas's pixels follow the cell's CSS size times devicePixelRatio, clamped to the pixelRatio prop (below 1
    // only when the prop asks for less than 1), as three sizes a canvas: floor(CSS size × ratio).
    const measure = () => {
      const size = layoutSize(cell);
      const ratio = Math.min(
        Math.max(Math.min(1, pixelRatioRef.current), window.devicePixelRatio || 1),
        pixelRatioRef.current,
      );
      const width = Math.floor(size.width * ratio);
      const height = Math.floor(size.height * ratio);
      canvas.style.width = `${size.width}px`;
      canvas.style.height = `${size.height}px`;
      // Setting a canvas's size clears it: only when it changes.
      if (canvas.width !== width) canvas.width = width;
      if (canvas.height !== height) canvas.height = height;
      next.resize(width, height, ratio);
    };
    measure();
    measureRef.current = measure;
    setTarget(next);
    const resize = typeof ResizeObserver === 'undefined' ? null : new ResizeObserver(measure);
    resize?.observe(cell);
    // A change of devicePixelRatio alone (browser zoom, a window moved to another screen) resizes no element: a media
    // query of the current ratio says when it stops matching, and the canvas is measured again at the new one.
    let ratioQuery: MediaQueryList | null = null;
    const watchRatio = () => {
      ratioQuery?.removeEventListener('change', onRatio);
      ratioQuery =
        typeof matchMedia === 'undefined' ? null : matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
      ratioQuery?.addEventListener('change', onRatio);
    };
    const onRatio = () => {
      measure();
      watchRatio();
    };
    watchRatio();
    const stopWatching = () => {
      resize?.disconnect();
      ratioQuery?.removeEventListener('change', onRatio);
    };
    if (typeof IntersectionObserver === 'undefined') return stopWatching;
    // Only viewports on or near the screen draw (the margin, half a screen, draws them before they scroll in); one off
    // screen keeps its last picture and draws what changed meanwhile when it comes back.
    const rect = cell.getBoundingClientRect();
    const margin = window.innerHeight / 2;
    next.setVisible(
      rect.bottom >= -margin &&
        rect.top <= window.innerHeight + margin &&
        rect.right >= 0 &&
        rect.left <= window.innerWidth,
    );
    const observer = new IntersectionObserver(
      (entries) => {
        const entry = entries[entries.length - 1];
        if (!entry) return;
        next.setVisible(entry.isIntersecting);
      },
      { rootMargin: '50% 0px 50% 0px' },
    );
    observer.observe(cell);
    return () => {
      observer.disconnect();
      stopWatching();
    };
  }, [cellRef, canvasRef]);
  const pixelRatioRef = useRef(pixelRatio);
  pixelRatioRef.current = pixelRatio;
  const measureRef = useRef<(() => void) | null>(null);
  useLayoutEffect(() => measureRef.current?.(), [pixelRatio]);

  // The view joins the shared renderer with the context of its antialiasing, and leaves it with the cell.
  const content = useMemo(
    () =>
      drawing &&
      target && <drawing.ViewportScene model={model} slot={slot} store={store} onDrawn={onDrawn} target={target} />,
    [drawing, model, slot, store, onDrawn, target],
  );
  const shared = useRef<{ entry: ReturnType<Renderer['addSharedView']>; content: ReactNode } | null>(null);
  const contentRef = useRef(content);
  contentRef.current = content;
  useLayoutEffect(() => {
    if (!target || !drawing || cpu) return;
    const registered = {
      entry: drawing.addSharedView(antialias, { ...view, target, content: contentRef.current }),
      content: contentRef.current,
    };
    shared.current = registered;
    return () => {
      shared.current = null;
      registered.entry.remove();
    };
  }, [antialias, target, view, drawing, cpu]);
  useLayoutEffect(() => {
    const registered = shared.current;
    if (!registered || !target || registered.content === content) return;
    registered.content = content;
    registered.entry.update({ ...view, target, content });
  }, [content, target, view]);

  return drawingFailed;
}
