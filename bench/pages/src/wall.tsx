// The wall: eight three-view `<ShadingViewports>` on one screen (the runner's window is 1920×1340 CSS pixels), in a
// grid of two columns, all showing the same BufferGeometry, without panels so that every viewport is on screen. Timed
// from `root.render` until every instance's `data-ready` is "true" with each of its viewports shaded, or until the
// run stops (a time limit, or no new draw and no new ready instance for a while), saying how many were drawn.
//
// A viewport is shaded when its canvas shows the mesh: a 2D canvas (fed by drawImage from a shared context) or a
// canvas showing transferred bitmaps when its centre pixel is opaque and differs from its corner (the background); a WebGL canvas when its context has made a
// draw call and is not lost (its drawing buffer is cleared once presented, so a canvas that drew in an earlier frame
// than its instance's last one cannot be read back; when it can be, its centre must differ from its corner too).
import './instrumentWebGL';
import './countGeometries';
import { createRoot } from 'react-dom/client';
import { ShadingViewports } from 'shading-viewports';
import type { BufferGeometry } from 'three';
import { benchSphere, triangleCount } from './benchMeshes';
import { canvasContext, drawsOf, webglCounters } from './instrumentWebGL';
import { readPixel } from './syncFrame';

/** What the runner asks for. */
export interface WallOptions {
  triangles: number;
  instances: number;
  columns: number;
  /** Stop after this long in any case. */
  timeoutMs: number;
  /** Stop when nothing was drawn and no instance became ready for this long. */
  stallMs: number;
}

/** What a wall run measured. */
export interface WallResult {
  triangles: number;
  instances: number;
  viewports: number;
  /** From root.render until every instance was ready and shaded; null when the run stopped before. */
  allReadyMs: number | null;
  /** Per instance: when it was first ready with all its viewports shaded (ms since root.render), or null. */
  readyMs: (number | null)[];
  instancesReady: number;
  /** Viewports shaded at the end (whether or not their instance is ready), of `viewports`. */
  viewportsDrawn: number;
  /** Viewports with a canvas at the end (live or not). */
  viewportsWithCanvas: number;
  stopped: 'all ready' | 'timeout' | 'stalled';
  elapsedMs: number;
  contextsCreated: number;
  contextsLost: number;
  gpuBufferBytesLive: number;
  /** Bytes of one copy of the mesh: every attribute array and the index. */
  meshBytes: number;
  /** The first viewport's CSS width and its canvas's drawing-buffer width. */
  viewportCssWidth: number;
  canvasWidth: number;
}

const host = document.getElementById('root') as HTMLElement;
let geometry: BufferGeometry | null = null;

function bytesOf(mesh: BufferGeometry): number {
  let bytes = mesh.getIndex()?.array.byteLength ?? 0;
  for (const attribute of Object.values(mesh.attributes)) bytes += attribute.array.byteLength;
  return bytes;
}

/** Whether a viewport cell's canvas shows the mesh (see the header). */
function shaded(cell: Element): boolean {
  for (const canvas of Array.from(cell.querySelectorAll('canvas'))) {
    const entry = canvasContext(canvas);
    if (!entry) continue;
    const centre = readPixel(canvas);
    const corner = readPixel(canvas, 0, 0);
    const shows = !!centre && !!corner && centre[3]! > 0 && centre.join() !== corner.join();
    if (entry.kind === '2d' || entry.kind === 'bitmap') return shows;
    if (entry.kind === 'webgl') {
      if (entry.context.isContextLost() || drawsOf(entry.context) === 0) return false;
      return centre?.[3] === 0 ? true : shows;
    }
  }
  return false;
}

function run(options: WallOptions): Promise<WallResult> {
  if (!geometry) throw new Error('makeMesh first');
  const mesh = geometry;
  host.style.display = 'grid';
  host.style.gridTemplateColumns = `repeat(${options.columns}, minmax(0, 1fr))`;
  host.style.gap = '4px';
  const readyMs: (number | null)[] = Array.from({ length: options.instances }, () => null);
  return new Promise((resolve) => {
    let start = 0;
    let lastProgress = 0;
    let lastDraws = -1;
    let readyCount = 0;
    let done = false;
    const roots = () => Array.from(host.querySelectorAll('[data-shading-viewports]'));
    const finish = (stopped: WallResult['stopped']) => {
      if (done) return;
      done = true;
      observer.disconnect();
      clearInterval(timer);
      const end = performance.now();
      const cells = Array.from(host.querySelectorAll('[data-shading]'));
      const first = cells[0];
      resolve({
        triangles: triangleCount(mesh),
        instances: options.instances,
        viewports: cells.length,
        allReadyMs: stopped === 'all ready' ? Math.max(...(readyMs as number[])) : null,
        readyMs,
        instancesReady: readyCount,
        viewportsDrawn: cells.filter(shaded).length,
        viewportsWithCanvas: cells.filter((cell) => cell.querySelector('canvas')).length,
        stopped,
        elapsedMs: end - start,
        contextsCreated: webglCounters.contextsCreated,
        contextsLost: webglCounters.contextsLost,
        gpuBufferBytesLive: webglCounters.bufferBytesLive,
        meshBytes: bytesOf(mesh),
        viewportCssWidth: first ? first.getBoundingClientRect().width : 0,
        canvasWidth: first?.querySelector('canvas')?.width ?? 0,
      });
    };
    // A microtask after the task that set data-ready: the frame that made the instance ready is still readable.
    const observer = new MutationObserver((records) => {
      const now = performance.now();
      const all = roots();
      for (const record of records) {
        const target = record.target as Element;
        const index = all.indexOf(target);
        if (index < 0 || readyMs[index] !== null || target.getAttribute('data-ready') !== 'true') continue;
        if (!Array.from(target.querySelectorAll('[data-shading]')).every(shaded)) continue;
        readyMs[index] = now - start;
        readyCount++;
        lastProgress = now;
      }
      if (readyCount === options.instances) finish('all ready');
    });
    observer.observe(host, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
    const timer = setInterval(() => {
      const now = performance.now();
      if (webglCounters.draws !== lastDraws) {
        lastDraws = webglCounters.draws;
        lastProgress = now;
      }
      if (now - start > options.timeoutMs) finish('timeout');
      else if (now - lastProgress > options.stallMs) finish('stalled');
    }, 100);
    start = performance.now();
    lastProgress = start;
    createRoot(host).render(
      <>
        {Array.from({ length: options.instances }, (_, i) => (
          <div key={i} style={{ minWidth: 0 }}>
            <ShadingViewports mesh={mesh} controls={false} />
          </div>
        ))}
      </>,
    );
  });
}

declare global {
  interface Window {
    wallBench: { makeMesh(triangles: number): { triangles: number; vertices: number }; run: typeof run };
  }
}

window.wallBench = {
  makeMesh(triangles) {
    geometry = benchSphere(triangles);
    return { triangles: triangleCount(geometry), vertices: geometry.getAttribute('position').count };
  },
  run,
};
