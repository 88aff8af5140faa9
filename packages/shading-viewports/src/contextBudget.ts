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
  /** Gives the context up: capture a still image and unmount the canvas. */
  release(): void;
  /** The context it waited for is granted: mount the canvas. */
  grant(): void;
}

/** Live contexts allowed on one page: one less than Chromium's 16, so a page's own canvas still fits. */
export const MAX_LIVE_CONTEXTS = 15;

const live = new Set<ContextHolder>();
const waiting = new Set<ContextHolder>();

/** Asks for a context; true when granted, possibly after releasing an off-screen holder. */
export function acquireContext(holder: ContextHolder, limit = MAX_LIVE_CONTEXTS): boolean {
  if (live.has(holder)) return true;
  while (live.size >= limit) {
    let oldest: ContextHolder | null = null;
    for (const other of live) if (!other.visible && (!oldest || other.lastVisible < oldest.lastVisible)) oldest = other;
    // Every live context is on screen: this one waits (it keeps its still image) until one scrolls away.
    if (!oldest) {
      waiting.add(holder);
      return false;
    }
    live.delete(oldest);
    oldest.release();
  }
  waiting.delete(holder);
  live.add(holder);
  return true;
}

/** Returns a context to the budget (the holder unmounted its canvas, or left the page). */
export function releaseContext(holder: ContextHolder): void {
  waiting.delete(holder);
  if (live.delete(holder)) grantWaiting();
}

/** Call when a holder's visibility changed: a visible waiting holder may now take an off-screen one's place. */
export function visibilityChanged(): void {
  grantWaiting();
}

function grantWaiting() {
  for (const holder of [...waiting]) {
    if (!holder.visible) continue;
    if (!acquireContext(holder)) return;
    holder.grant();
  }
}

/** How many contexts are live now (for tests and the benchmark). */
export function liveContextCount(): number {
  return live.size;
}
