// The interface both benchmark pages put on `window.bench`, so bench/run.mjs drives them the same way.
import type { GeometryCounters } from './countGeometries';
import type { WebGLCounters } from './instrumentWebGL';
import type { SyncedFrame } from './syncFrame';

/** The canvases' layout: every page shows three canvases of this many CSS pixels square. */
export const CANVAS_SIZE = 400;

/** A mesh made for the benchmark. */
export interface MeshInfo {
  triangles: number;
  vertices: number;
}

/** What a first frame returns. */
export interface MountResult extends SyncedFrame {
  /** Drawing-buffer sizes of the canvases. */
  canvases: { width: number; height: number }[];
  /** The first canvas's WebGL context attributes (antialias, alpha, …). */
  contextAttributes: WebGLContextAttributes | null;
}

/** Counters of one page. */
export interface PageCounters {
  webgl: WebGLCounters;
  geometries: GeometryCounters;
  /** React commits seen by the page's `<Profiler>` (component pages only; always 0 in a plain production build). */
  profilerCommits: number;
  /** Times `onReady` was called (component pages) or a frame was finished (baseline). */
  readyCount: number;
}

/** One commit seen through the React DevTools hook, and the components (by function name) that rendered in it. */
export interface CommitRecord {
  /** 1 is react-dom (the first renderer to load); others are r3f's reconciler. */
  renderer: number;
  /** Components inside leva's `<LevaPanel>` subtree. */
  panel: string[];
  /** All other components: the package's own (ShadingViewports, Viewport, Canvas, the scene). */
  other: string[];
}

/** What a benchmark page offers the runner. */
export interface BenchPage {
  kind: 'component' | 'baseline';
  /** Makes the mesh that `mount` will give (not timed). */
  makeMesh(triangles: number): MeshInfo;
  /** Shows the mesh in three canvases; resolves when all three show it, with the time since the mesh was given. */
  mount(): Promise<MountResult>;
  /** Turns all three views by one arrow-key step (ArrowRight on the first canvas) and waits for the frame. */
  frame(): Promise<SyncedFrame>;
  /**
   * Changes a prop and waits for the frame: the light position of `lightPositionForStep(step)` (component: the root
   * re-rendered with the new `light` prop; baseline: the uniform written, all three drawn in the same task).
   */
  propFrame(step: number): Promise<SyncedFrame>;
  /** Every WebGL2 call, by name, made during `frames` frames. */
  glCensus(frames: number): Promise<Record<string, number>>;
  /** Waits `ms` with nothing changing and returns the draw calls made meanwhile. */
  idle(ms: number): Promise<number>;
  /** Removes the canvases and frees their contexts. */
  unmount(): void;
  counters(): PageCounters;
  resetCounters(): void;
  /** Resolves when `readyCount` exceeds `count` (component pages: onReady), or rejects after `timeoutMs`. */
  waitReadyCount(count: number, timeoutMs: number): Promise<number>;
  /** Commits recorded by the DevTools hook (profiling page only). */
  commits?(): CommitRecord[];
}

declare global {
  interface Window {
    bench: BenchPage;
  }
}
