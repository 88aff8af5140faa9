import { useRef, useState, type CSSProperties, type KeyboardEvent, type PointerEvent, type ReactNode } from 'react';
import { Quaternion, Vector3 } from 'three';
import type { ShadingStore } from '../store/createShadingStore';
import { SHADING_MODEL_LABELS, type ShadingModel } from '../models/shadingModels';
import { DRAG_RADIANS_PER_WIDTH, KEY_ROTATION_RADIANS } from '../core/viewConstants';
import { useSharedView } from './useSharedView';
import { useViewName } from './useViewName';
import { PROP_TABLE } from '../props/propTable';
import { canvasStyle, cellStyle, failureStyle, focusRingStyle, labelStyle, noticeStyle } from './viewportStyles';

/** Props of one viewport: a canvas that draws the instance's mesh with one shading model. */
export interface ViewportProps {
  /** The shading model of this viewport. */
  model: ShadingModel;
  /** The viewport's position from the left. */
  slot: number;
  /** The instance's store. */
  store: ShadingStore;
  /** Called after each frame with the store version it showed. */
  onDrawn: (slot: number, version: number) => void;
  /** Multisample antialiasing (the page's shared renderer has a context with it and one without). */
  antialias: boolean;
  /** The most device pixels per CSS pixel the canvas draws at. */
  pixelRatio: number;
  /** True when the page has no GPU renderer: the viewport is drawn on the CPU, and says so. */
  cpu: boolean;
  /** The cell's size in the instance's arrangement (side by side, or in rows). */
  layoutStyle?: CSSProperties;
  /** CSS background shown before the first frame. */
  background: string;
  /** Shown over the picture, inside the cell (a failed student shader's message). */
  overlay?: ReactNode;
  /** How the viewport's accessible name calls the mesh ("the teapot", "bunny.obj"). */
  meshName: string;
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

/** The keys that put the focused view back to its starting rotation, as a double-click does. */
export const RESET_KEYS: readonly string[] = ['Home', '0'];

/** The zoom range of a pinch: the panel's zoom slider's. */
const ZOOM_SETTINGS = PROP_TABLE.zoom.panel?.[0]?.settings;
const MIN_ZOOM = ZOOM_SETTINGS?.min ?? 0.25;
const MAX_ZOOM = ZOOM_SETTINGS?.max ?? 4;

/** CSS pixels a finger moves before its direction says whether it turns the model (sideways) or scrolls (up, down). */
const TOUCH_SLOP = 8;

type Point = { x: number; y: number };
const distance = (a: Point, b: Point) => Math.hypot(a.x - b.x, a.y - b.y);

/**
 * One viewport: a `[data-shading]` element holding exactly one canvas. Dragging in it (or the arrow keys while
 * its canvas has focus) rotates the model in this viewport only, unless the instance is linked; a double-click, Home
 * or 0 resets the view. The canvas is an image named after what it shows (describeView), and wears a ring while it
 * has keyboard focus. On a touch screen a vertical swipe scrolls the page, a sideways drag turns the model and a pinch
 * zooms all viewports of the instance (the zoom prop's value, as the panel's slider sets it). The wheel is never taken.
 */
export function Viewport({
  model,
  slot,
  store,
  onDrawn,
  antialias,
  pixelRatio,
  cpu,
  background,
  layoutStyle,
  overlay,
  meshName,
}: ViewportProps) {
  // `turning` is false while a finger has not yet shown whether it turns the model or scrolls the page.
  const drag = useRef<{ pointerId: number; x: number; y: number; turning: boolean } | null>(null);
  // The fingers (or pen, or mouse) down on this viewport, and the pinch they make when there are two.
  const pointers = useRef(new Map<number, Point>());
  const pinch = useRef<{ distance: number; zoom: number } | null>(null);
  const cellRef = useRef<HTMLDivElement>(null);
  const canvasRef = useRef<HTMLCanvasElement>(null);
  // The focus ring shows while the canvas has focus from the keyboard (`:focus-visible`), or once a key turned it.
  const [ringShown, setRingShown] = useState(false);
  const name = useViewName(store, slot, model, meshName, () => pointers.current.size > 0, canvasRef);
  const drawingFailed = useSharedView({ cellRef, canvasRef, antialias, pixelRatio, model, slot, store, onDrawn, cpu });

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
    if (pointers.current.size === 1)
      drag.current = {
        pointerId: event.pointerId,
        x: event.clientX,
        y: event.clientY,
        turning: event.pointerType !== 'touch',
      };
  };
  const onPointerMove = (event: PointerEvent<HTMLDivElement>) => {
    if (pointers.current.has(event.pointerId))
      pointers.current.set(event.pointerId, { x: event.clientX, y: event.clientY });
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
    if (event.altKey || event.ctrlKey || event.metaKey) return;
    if (RESET_KEYS.includes(event.key)) {
      event.preventDefault();
      setRingShown(true);
      store.resetRotation(slot);
      return;
    }
    const direction = ARROW_KEYS[event.key];
    if (!direction) return;
    event.preventDefault();
    setRingShown(true);
    store.rotate(slot, viewRotation(direction[0] * KEY_ROTATION_RADIANS, direction[1] * KEY_ROTATION_RADIANS));
  };

  return (
    <div
      ref={cellRef}
      data-shading={model}
      style={{ ...cellStyle, ...layoutStyle, background }}
      onPointerDown={onPointerDown}
      onPointerMove={onPointerMove}
      onPointerUp={endDrag}
      onPointerCancel={endDrag}
      onDoubleClick={() => store.resetRotation(slot)}
      onKeyDown={onKeyDown}
    >
      <canvas
        ref={canvasRef}
        style={canvasStyle}
        tabIndex={0}
        onFocus={(event) => setRingShown(event.currentTarget.matches(':focus-visible'))}
        onBlur={() => setRingShown(false)}
        role="img"
        aria-label={name}
      />
      {cpu && (
        <p data-shading-notice="webgl-unavailable" style={noticeStyle}>
          No WebGL here: drawn on the CPU. Turn on WebGL or hardware acceleration for the GPU.
        </p>
      )}
      {drawingFailed && (
        <p role="alert" style={failureStyle}>
          {drawingFailed}
        </p>
      )}
      <span style={labelStyle} aria-hidden="true" data-shading-label="">
        {SHADING_MODEL_LABELS[model]}
      </span>
      {overlay}
      {ringShown && <div style={focusRingStyle} data-shading-focus="" />}
    </div>
  );
}
