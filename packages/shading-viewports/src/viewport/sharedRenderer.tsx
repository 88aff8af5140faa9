import { advance, createPortal, createRoot, type ReconcilerRoot, type RootState } from '@react-three/fiber';
import { Fragment, useSyncExternalStore, type ReactNode } from 'react';
import { recordShaderFailure } from './shaderFailure';
import { getConsoleFunction, setConsoleFunction, type Camera, type Scene, type WebGLRenderer } from 'three';
import type { ViewTarget } from './ViewTarget';
import { stopTransfers, transfersFrames, type SharedCanvas } from './frameHandoff';
import { reportWebGLFailure } from './webglSupport';
import { WebGLUnavailableError, type WebGLUnavailableReason } from './WebGLUnavailableError';

/**
 * One WebGL context per page (two at most: with and without antialiasing) draws every viewport of every instance.
 * Each context is an r3f root on a canvas that is never in the document; each viewport is a portal into it with its
 * own scene and camera. Where the browser can (an OffscreenCanvas's transferToImageBitmap), the context's canvas is an
 * OffscreenCanvas of the view's size and each frame is handed whole, without a copy, to the canvas the viewport shows
 * (a `bitmaprenderer` context); elsewhere the frame is copied into the viewport's 2D canvas (drawImage). Either way in
 * the same task as the draw. A mesh drawn by several viewports is uploaded once, and a program is compiled once per
 * page per shader text.
 */

/** One viewport in the shared root: what it draws (a portal's contents) into which scene, seen by which camera. */
export interface SharedView {
  scene: Scene;
  camera: Camera;
  target: ViewTarget;
  /** The r3f elements of the view, rendered inside the shared root. */
  content: ReactNode;
}

/** A page-wide context: its r3f root, its views, and who listens for changes of their list. */
interface SharedContext {
  antialias: boolean;
  canvas: SharedCanvas;
  root: ReconcilerRoot<SharedCanvas>;
  views: Map<number, SharedView>;
  list: [number, SharedView][];
  listeners: Set<() => void>;
  gl: WebGLRenderer | null;
  closeTimer: number;
}

// Renderers whose context is lost now (kept from the loss events, so a frame need not ask the driver).
const lost = new WeakSet<WebGLRenderer>();

/** Whether `gl`'s context is lost (until three has restored it). */
export function contextLost(gl: WebGLRenderer): boolean {
  return lost.has(gl);
}

// Each context's frame, by its renderer: what a view asks for when it has something new to show.
const frames = new WeakMap<WebGLRenderer, () => void>();

/**
 * Draws every view of `gl`'s context that is out of date, once the current task's work is done (a microtask): all the
 * changes of one event are drawn together, in the same task as the event, as a page that draws synchronously would.
 */
export function requestFrame(gl: WebGLRenderer): void {
  frames.get(gl)?.();
}

/** The frame function of a context: runs r3f's frame (every view's useFrame) at most once per task. */
function framer(state: RootState): () => void {
  let queued = false;
  return () => {
    if (queued) return;
    queued = true;
    queueMicrotask(() => {
      queued = false;
      advance(performance.now(), false, state.get());
    });
  };
}

/** A context lost for another reason than our own release is replaced by a new one after this long. */
const RESTORE_AFTER_MS = 400;
/** A context with no views left is released after this long (a remount in between keeps it). */
const RELEASE_AFTER_MS = 1000;

const contexts = new Map<boolean, SharedContext>();
let nextId = 1;

/**
 * Adds a view to the page's shared context for `antialias`; the returned functions update its contents and remove
 * it. The context is made with the first view and released a little after its last one goes.
 */
export function addSharedView(
  antialias: boolean,
  view: SharedView,
): { update(view: SharedView): void; remove(): void } {
  const id = nextId++;
  let context = contextFor(antialias, 'no-context', view.target);
  context.views.set(id, view);
  changed(context);
  return {
    update(next) {
      context = contextFor(antialias);
      context.views.set(id, next);
      changed(context);
    },
    remove() {
      const current = contexts.get(antialias);
      if (!current?.views.delete(id)) return;
      changed(current);
      shrinkToViews(current);
      if (current.views.size === 0) current.closeTimer = window.setTimeout(() => close(current), RELEASE_AFTER_MS);
    },
  };
}

function changed(context: SharedContext): void {
  context.list = [...context.views];
  for (const listener of context.listeners) listener();
}

/**
 * The shared drawing buffer grows to the largest view it draws; when the large figures leave, it shrinks to the
 * largest of those left (its pixels are memory the page keeps).
 */
function shrinkToViews(context: SharedContext): void {
  const gl = context.gl;
  // An OffscreenCanvas is sized to each view as it draws; it too gives back the pixels of a large view that left.
  if (!gl || context.views.size === 0) return;
  let width = 1;
  let height = 1;
  for (const view of context.views.values()) {
    width = Math.max(width, view.target.width);
    height = Math.max(height, view.target.height);
  }
  const shared = gl.domElement;
  if (shared.width > width || shared.height > height)
    gl.setSize(Math.min(shared.width, width), Math.min(shared.height, height), false);
}

/**
 * The page's context for `antialias`, made on first use. `first` is the view it is made for: its drawing buffer starts
 * at that view's size, so the first frame does not allocate it twice.
 */
function contextFor(
  antialias: boolean,
  failure: WebGLUnavailableReason = 'no-context',
  first?: ViewTarget,
): SharedContext {
  const existing = contexts.get(antialias);
  if (existing) {
    window.clearTimeout(existing.closeTimer);
    return existing;
  }
  const transfers = transfersFrames();
  const width = Math.max(1, first?.width ?? 1);
  const height = Math.max(1, first?.height ?? 1);
  const canvas: SharedCanvas = transfers ? new OffscreenCanvas(width, height) : document.createElement('canvas');
  // r3f makes a THREE.Clock for each root, which three reports as deprecated, and three reports a context it cannot
  // make, which the package reports itself (WEBGL_UNAVAILABLE): while the root is made, the package's roots say nothing.
  const previous = getConsoleFunction();
  setConsoleFunction((kind, message, ...rest) => {
    if (
      /^THREE\.(Clock:|WebGLRenderer: (.*Error creating WebGL context|A WebGL context could not be created))/.test(
        message,
      )
    )
      return;
    if (previous) previous(kind, message, ...rest);
    else console[kind](message, ...rest);
  });
  const quiet = () => setConsoleFunction(previous as Parameters<typeof setConsoleFunction>[0]);
  let root: ReconcilerRoot<SharedCanvas>;
  try {
    root = createRoot(canvas);
  } catch (error) {
    quiet();
    throw error;
  }
  const context: SharedContext = {
    antialias,
    canvas,
    root,
    views: new Map(),
    list: [],
    listeners: new Set(),
    gl: null,
    closeTimer: 0,
  };
  contexts.set(antialias, context);
  // A context that cannot be made (no WebGL, or none left after a loss) turns every figure to drawing on the CPU;
  // one that an OffscreenCanvas cannot make is tried once more on a canvas element, with the same views.
  const fail = (error: unknown) => {
    if (contexts.get(antialias) !== context) return;
    contexts.delete(antialias);
    if (transfers) {
      stopTransfers();
      moveViews(context, contextFor(antialias, failure, first));
      return;
    }
    reportWebGLFailure(new WebGLUnavailableError(failure, { cause: error }));
  };
  let configured: Promise<unknown>;
  try {
    configured = root.configure({
      gl: { antialias },
      dpr: 1,
      // Frames are run by requestFrame, not by r3f's animation-frame loop.
      frameloop: 'never',
      flat: true,
      linear: true,
      size: { width, height, top: 0, left: 0 },
      onCreated: (state) => {
        context.gl = state.gl;
        const frame = framer(state);
        frames.set(state.gl, frame);
        // Views mounted before the renderer was ready asked for a frame that could not run yet: they draw now.
        frame();
        // Each view sets its own viewport and scissor box before it draws.
        state.gl.setScissorTest(true);
        state.gl.debug.onShaderError = recordShaderFailure;
        watchContextLoss(context, state.gl);
      },
    });
  } catch (error) {
    configured = Promise.reject(error);
  }
  configured
    .finally(quiet)
    .then(() => root.render(<SharedViews context={context} />))
    .catch(fail);
  return context;
}

/** Releases a context that has no views: r3f's unmount frees the renderer and loses the context. */
function close(context: SharedContext): void {
  if (context.views.size > 0 || contexts.get(context.antialias) !== context) return;
  contexts.delete(context.antialias);
  context.root.unmount();
}

/**
 * three restores a lost context when the browser allows it, and every view draws again then; a context that is not
 * back within RESTORE_AFTER_MS is replaced by a new one, into which the same views are rendered.
 */
function watchContextLoss(context: SharedContext, gl: WebGLRenderer): void {
  let timer = 0;
  const canvas = gl.domElement;
  canvas.addEventListener('webglcontextlost', () => {
    lost.add(gl);
    window.clearTimeout(timer);
    timer = window.setTimeout(() => {
      if (contexts.get(context.antialias) !== context || !gl.getContext().isContextLost()) return;
      contexts.delete(context.antialias);
      context.root.unmount();
      moveViews(context, contextFor(context.antialias, 'lost'));
    }, RESTORE_AFTER_MS);
  });
  canvas.addEventListener('webglcontextrestored', () => {
    lost.delete(gl);
    window.clearTimeout(timer);
    for (const view of context.views.values()) view.target.requestDraw();
  });
}

/** Mounts `from`'s views again into the context that replaces it; they keep their ids' order, and draw anew. */
function moveViews(from: SharedContext, to: SharedContext): void {
  for (const [id, view] of from.views) to.views.set(id, view);
  changed(to);
  for (const view of from.views.values()) view.target.requestDraw();
}

/** The shared root's contents: a portal per view, each with the view's scene and camera. */
function SharedViews({ context }: { context: SharedContext }) {
  const list = useSyncExternalStore(
    (listener) => {
      context.listeners.add(listener);
      return () => context.listeners.delete(listener);
    },
    () => context.list,
  );
  return (
    <>
      {list.map(([id, view]) => (
        <Fragment key={id}>{createPortal(view.content, view.scene, { camera: view.camera as never })}</Fragment>
      ))}
    </>
  );
}
