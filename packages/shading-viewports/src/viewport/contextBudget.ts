/**
 * The page-wide budget of live WebGL contexts. Chromium keeps 16 per page and silently drops the oldest past that,
 * so every viewport asks here before it mounts a canvas. When the budget is full, the viewport that has been off
 * screen the longest is asked to let go of its canvas (it keeps a still image of its last frame instead).
 */

/** A viewport that holds, or wants, a live context. */
export interface ContextHolder {
  /** Whether it is on (or near) the screen now. */
  visible: boolean;
  /** When it was last on screen, for choosing whom to release. */
  lastVisible: number;
  /** Gives the context up: capture a still image and unmount the canvas; returns the context going away, if any. */
  release(): GoingContext;
  /** The context it waited for is granted: mount the canvas. */
  grant(): void;
}

/** A WebGL context that its canvas's unmounting will lose (r3f's teardown loses it a little later), or null. */
export type GoingContext = WebGLRenderingContext | WebGL2RenderingContext | null;

/** Live contexts allowed on one page: one less than Chromium's 16, so a page's own canvas still fits. */
export const MAX_LIVE_CONTEXTS = 15;

/** A context whose loss has not been seen after this long no longer counts. */
const CLOSE_TIMEOUT_MS = 2000;

const live = new Set<ContextHolder>();
const waiting = new Set<ContextHolder>();
// Released contexts that still exist: they count until they are lost, or the next canvas would make one too many and
// Chromium would drop the oldest context on the page, wherever it is.
const closing = new Set<object>();

const full = () => live.size + closing.size >= MAX_LIVE_CONTEXTS;

/**
 * Asks for a context; true when granted. When the budget is full, off-screen holders are released (one per visible
 * holder waiting) and this one waits: it is granted once enough of their contexts are gone.
 */
export function acquireContext(holder: ContextHolder): boolean {
  if (live.has(holder)) return true;
  waiting.add(holder);
  let wanted = 0;
  for (const other of waiting) if (other.visible || other === holder) wanted++;
  while (full() && closing.size < wanted) {
    let oldest: ContextHolder | null = null;
    for (const other of live) if (!other.visible && (!oldest || other.lastVisible < oldest.lastVisible)) oldest = other;
    // Every live context is on screen: this one waits (it keeps its still image) until one scrolls away.
    if (!oldest) break;
    live.delete(oldest);
    startClosing(oldest.release());
  }
  if (full()) return false;
  waiting.delete(holder);
  live.add(holder);
  return true;
}

/** Returns a context to the budget (the holder unmounted its canvas, or left the page), with the context going. */
export function releaseContext(holder: ContextHolder, going: GoingContext = null): void {
  waiting.delete(holder);
  if (!live.delete(holder)) return;
  startClosing(going);
  grantWaiting();
}

/** Call when a holder's visibility changed: a visible waiting holder may now take an off-screen one's place. */
export function visibilityChanged(): void {
  grantWaiting();
}

function startClosing(going: GoingContext): void {
  if (!going || going.isContextLost()) return;
  const key = {};
  closing.add(key);
  const done = () => {
    window.clearTimeout(timer);
    going.canvas.removeEventListener('webglcontextlost', done);
    if (closing.delete(key)) grantWaiting();
  };
  const timer = window.setTimeout(done, CLOSE_TIMEOUT_MS);
  going.canvas.addEventListener('webglcontextlost', done);
}

function grantWaiting() {
  for (const holder of [...waiting]) {
    if (!holder.visible) continue;
    if (!acquireContext(holder)) return;
    holder.grant();
  }
}
