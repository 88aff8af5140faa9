import type { RootState } from '@react-three/fiber';
import { useLayoutEffect, useRef, useState, type CSSProperties, type KeyboardEvent, type PointerEvent, type ReactNode } from 'react';
import { acquireContext, releaseContext, visibilityChanged, type ContextHolder } from './contextBudget';
import { Quaternion, Vector3 } from 'three';
import type { ShadingStore } from '../store/createShadingStore';
import { SHADING_MODEL_LABELS, type ShadingModel } from '../core/shadingModels';
import type { ShadingUniforms } from '../store/shadingUniforms';
import { SceneCanvas } from './SceneCanvas';
import { DRAG_RADIANS_PER_WIDTH, KEY_ROTATION_RADIANS } from '../core/viewConstants';
import { ViewportScene } from './ViewportScene';
import { PROP_TABLE } from '../props/propTable';

/** Props of one viewport: a canvas that draws the instance's mesh with one shading model. */
export interface ViewportProps {
  /** The shading model of this viewport. */
  model: ShadingModel;
  /** The viewport's position from the left. */
  slot: number;
  /** The instance's store. */
  store: ShadingStore;
  /** The instance's shared uniforms. */
  uniforms: ShadingUniforms;
  /** Called after each frame with the store version it showed. */
  onDrawn: (slot: number, version: number) => void;
  /** Multisample antialiasing of the canvas. */
  antialias: boolean;
  /** The most device pixels per CSS pixel the canvas draws at. */
  pixelRatio: number;
  /** The cell's size in the instance's arrangement (side by side, or in rows). */
  layoutStyle?: CSSProperties;
  /** CSS background shown before the first frame. */
  background: string;
  /** Shown over the picture, inside the cell (a failed student shader's message). */
  overlay?: ReactNode;
}

const X_AXIS = new Vector3(1, 0, 0);
const Y_AXIS = new Vector3(0, 1, 0);

/** The rotation, in view space, for a turn of `yaw` about the screen's vertical and `pitch` about its horizontal. */
function viewRotation(yaw: number, pitch: number): Quaternion {
  const about = new Quaternion().setFromAxisAngle(Y_AXIS, yaw);
  return new Quaternion().setFromAxisAngle(X_AXIS, pitch).multiply(about);
}

const ARROW_KEYS: Record<string, readonly [number, number]> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, -1],
  ArrowDown: [0, 1],
};

const cellStyle: CSSProperties = {
  position: 'relative',
  minWidth: 0,
  minHeight: 0,
  // Square from the column width, unless the container fixes the height (then both are set and it is ignored).
  aspectRatio: '1 / 1',
  width: '100%',
  height: '100%',
  overflow: 'hidden',
  // A vertical swipe scrolls the page, as anywhere else on it; a sideways drag and a pinch come to us (the browser
  // neither pans sideways nor zooms the page over the figure).
  touchAction: 'pan-y',
  cursor: 'grab',
};

/** The zoom range of a pinch: the panel's zoom slider's. */
const ZOOM_SETTINGS = PROP_TABLE.zoom.panel?.[0]?.settings;
const MIN_ZOOM = ZOOM_SETTINGS?.min ?? 0.25;
const MAX_ZOOM = ZOOM_SETTINGS?.max ?? 4;

/** CSS pixels a finger moves before its direction says whether it turns the model (sideways) or scrolls (up, down). */
const TOUCH_SLOP = 8;

type Point = { x: number; y: number };
const distance = (a: Point, b: Point) => Math.hypot(a.x - b.x, a.y - b.y);

const stillStyle: CSSProperties = { position: 'absolute', inset: 0, width: '100%', height: '100%', pointerEvents: 'none' };

/** A context lost for another reason than our own release is replaced by a new canvas after this long. */
const RESTORE_AFTER_MS = 400;

const labelStyle: CSSProperties = {
  position: 'absolute',
  left: 8,
  top: 6,
  font: '600 12px/1.2 system-ui, sans-serif',
  color: '#f2f2f2',
  textShadow: '0 1px 2px #000',
  pointerEvents: 'none',
  userSelect: 'none',
};

/**
 * One viewport: a `[data-shading]` element holding exactly one canvas. Dragging in it (or the arrow keys while
 * its canvas has focus) rotates the model in this viewport only, unless the instance is linked; a double-click
 * resets the view. On a touch screen a vertical swipe scrolls the page, a sideways drag turns the model and a pinch
 * zooms all viewports of the instance (the zoom prop's value, as the panel's slider sets it). The wheel is never taken.
 */
export function Viewport({ model, slot, store, uniforms, onDrawn, antialias, pixelRatio, background, layoutStyle, overlay }: ViewportProps) {
  // `turning` is false while a finger has not yet shown whether it turns the model or scrolls the page.
  const drag = useRef<{ pointerId: number; x: number; y: number; turning: boolean } | null>(null);
  // The fingers (or pen, or mouse) down on this viewport, and the pinch they make when there are two.
  const pointers = useRef(new Map<number, Point>());
  const pinch = useRef<{ distance: number; zoom: number } | null>(null);
  const label = `${SHADING_MODEL_LABELS[model]} shading`;
  const cellRef = useRef<HTMLDivElement>(null);
  const three = useRef<RootState | null>(null);
  // live: the canvas is mounted. still: the last frame, shown under the canvas (and instead of it when released).
  const [live, setLive] = useState(false);
  const [still, setStill] = useState<string | null>(null);
  // Bumped to replace a canvas whose context was lost and not restored.
  const [generation, setGeneration] = useState(0);

  // A layout effect: a cell already on screen mounts its canvas in the same commit, before the first paint.
  useLayoutEffect(() => {
    const cell = cellRef.current;
    if (!cell) return;
    const holder: ContextHolder = {
      visible: false,
      lastVisible: performance.now(),
      release: () => {
        const state = three.current;
        if (state) {
          // Draw once more and read it in the same task: the drawing buffer is not preserved between frames.
          state.gl.render(state.scene, state.camera);
          setStill(state.gl.domElement.toDataURL('image/png'));
        }
        three.current = null;
        setLive(false);
        return state ? state.gl.getContext() : null;
      },
      grant: () => setLive(true),
    };
    // On unmount: the budget counts this canvas's context until the browser has lost it.
    const letGo = () => {
      const going = three.current ? three.current.gl.getContext() : null;
      three.current = null;
      releaseContext(holder, going);
    };
    if (typeof IntersectionObserver === 'undefined') {
      holder.visible = true;
      if (acquireContext(holder)) setLive(true);
      return letGo;
    }
    // Only viewports on or near the screen hold a context; the margin (half a screen) starts them before they scroll in.
    const rect = cell.getBoundingClientRect();
    const margin = window.innerHeight / 2;
    if (rect.bottom >= -margin && rect.top <= window.innerHeight + margin && rect.right >= 0 && rect.left <= window.innerWidth) {
      holder.visible = true;
      holder.lastVisible = performance.now();
      if (acquireContext(holder)) setLive(true);
    }
    const observer = new IntersectionObserver(
      (entries) => {
        const entry = entries[entries.length - 1];
        if (!entry) return;
        holder.visible = entry.isIntersecting;
        holder.lastVisible = performance.now();
        if (holder.visible && acquireContext(holder)) setLive(true);
        if (!holder.visible) visibilityChanged();
      },
      { rootMargin: '50% 0px 50% 0px' },
    );
    observer.observe(cell);
    return () => {
      observer.disconnect();
      letGo();
    };
  }, []);

  /** The distance between the first two pointers down. */
  const spread = () => {
    const [a, b] = [...pointers.current.values()];
    return a && b ? distance(a, b) : 0;
  };
  const onPointerDown = (event: PointerEvent<HTMLDivElement>) => {
    if (event.button !== 0) return;
    event.currentTarget.setPointerCapture(event.pointerId);
    pointers.current.set(event.pointerId, { x: event.clientX, y: event.clientY });
    if (pointers.current.size === 2) {
      // A second finger: a pinch, not a turn.
      drag.current = null;
      pinch.current = { distance: spread(), zoom: store.getState().zoom };
      return;
    }
    if (pointers.current.size === 1) drag.current = { pointerId: event.pointerId, x: event.clientX, y: event.clientY, turning: event.pointerType !== 'touch' };
  };
  const onPointerMove = (event: PointerEvent<HTMLDivElement>) => {
    if (pointers.current.has(event.pointerId)) pointers.current.set(event.pointerId, { x: event.clientX, y: event.clientY });
    const start = pinch.current;
    if (start && pointers.current.size >= 2) {
      const now = spread();
      if (start.distance > 0 && now > 0) {
        const zoom = Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, (start.zoom * now) / start.distance));
        if (zoom !== store.getState().zoom) store.change({ zoom });
      }
      return;
    }
    let last = drag.current;
    if (!last || last.pointerId !== event.pointerId) return;
    if (!last.turning) {
      // A finger turns the model only when it starts sideways; one that starts up or down is the page's scroll (the
      // browser takes it, touch-action: pan-y, and may still send a move or two before its pointercancel).
      const dx = event.clientX - last.x;
      const dy = event.clientY - last.y;
      if (Math.hypot(dx, dy) < TOUCH_SLOP) return;
      if (Math.abs(dx) <= Math.abs(dy)) {
        drag.current = null;
        return;
      }
      last = { ...last, turning: true };
    }
    const radiansPerPixel = DRAG_RADIANS_PER_WIDTH / Math.max(1, event.currentTarget.clientWidth);
    const dx = event.clientX - last.x;
    const dy = event.clientY - last.y;
    drag.current = { ...last, x: event.clientX, y: event.clientY };
    if (dx !== 0 || dy !== 0) store.rotate(slot, viewRotation(dx * radiansPerPixel, dy * radiansPerPixel));
  };
  // A pointer that goes (or that the browser takes for a page scroll: pointercancel) ends its drag or pinch.
  const endDrag = (event: PointerEvent<HTMLDivElement>) => {
    pointers.current.delete(event.pointerId);
    if (pointers.current.size < 2) pinch.current = null;
    if (drag.current?.pointerId === event.pointerId) drag.current = null;
  };
  const onKeyDown = (event: KeyboardEvent<HTMLDivElement>) => {
    const direction = ARROW_KEYS[event.key];
    if (!direction) return;
    event.preventDefault();
    store.rotate(slot, viewRotation(direction[0] * KEY_ROTATION_RADIANS, direction[1] * KEY_ROTATION_RADIANS));
  };

  return (
    <div
      ref={cellRef}
      data-shading={model}
      data-live={live ? 'true' : 'false'}
      style={{ ...cellStyle, ...layoutStyle, background }}
      onPointerDown={onPointerDown}
      onPointerMove={onPointerMove}
      onPointerUp={endDrag}
      onPointerCancel={endDrag}
      onDoubleClick={() => store.resetRotation(slot)}
      onKeyDown={onKeyDown}
    >
      {still && <img src={still} alt="" style={stillStyle} draggable={false} />}
      {live && (
      <SceneCanvas
        key={generation}
        antialias={antialias}
        pixelRatio={pixelRatio}
        onCreated={(state) => {
          three.current = state;
          const canvas = state.gl.domElement;
          canvas.tabIndex = 0;
          canvas.setAttribute('aria-label', `${label} viewport: drag or use the arrow keys to rotate, double-click to reset`);
          // A context lost while this canvas is still ours (a driver reset, WEBGL_lose_context) is restored by three
          // when the browser allows; if it is not within RESTORE_AFTER_MS, a fresh canvas replaces this one.
          let timer = 0;
          canvas.addEventListener('webglcontextlost', () => {
            window.clearTimeout(timer);
            timer = window.setTimeout(() => {
              if (three.current === state && canvas.isConnected) setGeneration((g) => g + 1);
            }, RESTORE_AFTER_MS);
          });
          canvas.addEventListener('webglcontextrestored', () => {
            window.clearTimeout(timer);
            state.invalidate();
          });
        }}
      >
        <ViewportScene model={model} slot={slot} store={store} uniforms={uniforms} onDrawn={onDrawn} />
      </SceneCanvas>
      )}
      <span style={labelStyle} aria-hidden="true">
        {SHADING_MODEL_LABELS[model]}
      </span>
      {overlay}
    </div>
  );
}
