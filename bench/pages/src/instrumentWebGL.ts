// Counts what the pages ask of WebGL: draw calls (in all and per context), contexts created and lost, and the bytes
// handed to bufferData (uploaded in all, and still held by live buffers); and remembers which kind of context each
// canvas has, so that a read-back can read a 2D canvas or a WebGL one without creating a context. Imported first by every page, so the wrappers are in place before any context exists.
// Both pages carry the same wrappers, so their small cost falls on both sides of every ratio.

/** What the wrappers have counted since the page loaded (draws: since the last `resetDraws`). */
export interface WebGLCounters {
  draws: number;
  /** Contexts that bound a buffer. */
  contexts: number;
  /** WebGL contexts created by getContext (on canvases and OffscreenCanvases), and those lost since. */
  contextsCreated: number;
  contextsLost: number;
  bufferBytesUploaded: number;
  bufferBytesLive: number;
}

export const webglCounters: WebGLCounters = {
  draws: 0,
  contexts: 0,
  contextsCreated: 0,
  contextsLost: 0,
  bufferBytesUploaded: 0,
  bufferBytesLive: 0,
};

const liveBuffers = new Map<WebGLBuffer, number>();
const bound = new WeakMap<WebGL2RenderingContext, Map<number, WebGLBuffer | null>>();
const seenContexts = new WeakSet<WebGL2RenderingContext>();

function boundOf(gl: WebGL2RenderingContext): Map<number, WebGLBuffer | null> {
  let map = bound.get(gl);
  if (!map) {
    map = new Map();
    bound.set(gl, map);
  }
  if (!seenContexts.has(gl)) {
    seenContexts.add(gl);
    webglCounters.contexts++;
  }
  return map;
}

function byteSize(data: unknown, srcOffset?: number, length?: number): number {
  if (typeof data === 'number') return data;
  if (ArrayBuffer.isView(data)) {
    const bytesPerElement =
      'BYTES_PER_ELEMENT' in data ? (data as unknown as { BYTES_PER_ELEMENT: number }).BYTES_PER_ELEMENT : 1;
    if (length !== undefined && length > 0) return length * bytesPerElement;
    return data.byteLength - (srcOffset ?? 0) * bytesPerElement;
  }
  if (data instanceof ArrayBuffer) return data.byteLength;
  return 0;
}

/** A canvas's context, as the page's first getContext call made it (what kind, so a read-back never creates one). */
export type CanvasContext =
  | { kind: 'webgl'; context: WebGL2RenderingContext | WebGLRenderingContext }
  | { kind: '2d'; context: CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D }
  | { kind: 'bitmap'; context: ImageBitmapRenderingContext }
  | { kind: 'other'; context: unknown };

type AnyCanvas = HTMLCanvasElement | OffscreenCanvas;
const canvasContexts = new WeakMap<AnyCanvas, CanvasContext>();
const webglContexts: (WebGL2RenderingContext | WebGLRenderingContext)[] = [];

for (const Canvas of [HTMLCanvasElement, typeof OffscreenCanvas === 'undefined' ? null : OffscreenCanvas]) {
  if (!Canvas) continue;
  const getContext = Canvas.prototype.getContext as (this: AnyCanvas, ...args: unknown[]) => unknown;
  (Canvas.prototype as unknown as Record<string, unknown>).getContext = function (this: AnyCanvas, ...args: unknown[]) {
    const context = getContext.apply(this, args);
    if (context && !canvasContexts.has(this)) {
      const kind = String(args[0]);
      if (kind === 'webgl2' || kind === 'webgl' || kind === 'experimental-webgl') {
        const gl = context as WebGL2RenderingContext;
        canvasContexts.set(this, { kind: 'webgl', context: gl });
        webglContexts.push(gl);
        webglCounters.contextsCreated++;
        this.addEventListener('webglcontextlost', () => webglCounters.contextsLost++);
      } else if (kind === '2d') canvasContexts.set(this, { kind: '2d', context: context as CanvasRenderingContext2D });
      else if (kind === 'bitmaprenderer')
        canvasContexts.set(this, { kind: 'bitmap', context: context as ImageBitmapRenderingContext });
      else canvasContexts.set(this, { kind: 'other', context });
    }
    return context;
  };
}

/** The context a canvas has (null when it has none yet: asking it for one would create it). */
export function canvasContext(canvas: AnyCanvas): CanvasContext | null {
  return canvasContexts.get(canvas) ?? null;
}

/** The first WebGL context the page created that is not lost (the context attributes of a page whose canvases are 2D). */
export function firstLiveWebGLContext(): WebGL2RenderingContext | WebGLRenderingContext | null {
  return webglContexts.find((gl) => !gl.isContextLost()) ?? null;
}

const drawsByContext = new WeakMap<object, number>();

/** Draw calls a context has made since the page loaded. */
export function drawsOf(context: object): number {
  return drawsByContext.get(context) ?? 0;
}

const proto = WebGL2RenderingContext.prototype;
type DrawName = 'drawElements' | 'drawArrays' | 'drawElementsInstanced' | 'drawArraysInstanced' | 'drawRangeElements';
for (const name of [
  'drawElements',
  'drawArrays',
  'drawElementsInstanced',
  'drawArraysInstanced',
  'drawRangeElements',
] as DrawName[]) {
  const original = proto[name] as (...args: unknown[]) => void;
  (proto as unknown as Record<string, unknown>)[name] = function (this: WebGL2RenderingContext, ...args: unknown[]) {
    webglCounters.draws++;
    drawsByContext.set(this, (drawsByContext.get(this) ?? 0) + 1);
    return original.apply(this, args);
  };
}

const bindBuffer = proto.bindBuffer;
proto.bindBuffer = function (this: WebGL2RenderingContext, target: number, buffer: WebGLBuffer | null) {
  boundOf(this).set(target, buffer);
  return bindBuffer.call(this, target, buffer);
};

const bufferData = proto.bufferData as (...args: unknown[]) => void;
(proto as unknown as Record<string, unknown>).bufferData = function (this: WebGL2RenderingContext, ...args: unknown[]) {
  const [target, data, , srcOffset, length] = args as [number, unknown, number, number | undefined, number | undefined];
  const buffer = boundOf(this).get(target);
  const size = byteSize(data, srcOffset, length);
  webglCounters.bufferBytesUploaded += size;
  if (buffer) {
    webglCounters.bufferBytesLive += size - (liveBuffers.get(buffer) ?? 0);
    liveBuffers.set(buffer, size);
  }
  return bufferData.apply(this, args);
};

const deleteBuffer = proto.deleteBuffer;
proto.deleteBuffer = function (this: WebGL2RenderingContext, buffer: WebGLBuffer | null) {
  if (buffer && liveBuffers.has(buffer)) {
    webglCounters.bufferBytesLive -= liveBuffers.get(buffer) ?? 0;
    liveBuffers.delete(buffer);
  }
  return deleteBuffer.call(this, buffer);
};

// The start of the animation-frame callback now running, so a frame's time can be split into the wait for the
// frame and the work in it. Every rAF callback on the page (r3f's loop included) goes through this wrapper.
let rafStart = 0;
const requestFrame = window.requestAnimationFrame.bind(window);
window.requestAnimationFrame = (callback: FrameRequestCallback): number =>
  requestFrame((time) => {
    rafStart = performance.now();
    callback(time);
  });

/** When the animation-frame callback that is running (or ran last) started, in performance.now() time. */
export function lastFrameCallbackStart(): number {
  return rafStart;
}

// A census of every WebGL2 call by name, switched on only while `census` runs, so the runner can check that both
// pages send the GPU the same calls per frame.
const calls = new Map<string, number>();
let censusOn = false;
for (const name of Object.getOwnPropertyNames(proto)) {
  const descriptor = Object.getOwnPropertyDescriptor(proto, name);
  if (name === 'constructor' || !descriptor || typeof descriptor.value !== 'function') continue;
  const original = descriptor.value as (...args: unknown[]) => unknown;
  (proto as unknown as Record<string, unknown>)[name] = function (this: WebGL2RenderingContext, ...args: unknown[]) {
    if (censusOn) calls.set(name, (calls.get(name) ?? 0) + 1);
    return original.apply(this, args);
  };
}

/** Counts the WebGL2 calls, by name, made while `run` runs. */
export async function glCensus(run: () => Promise<unknown>): Promise<Record<string, number>> {
  calls.clear();
  censusOn = true;
  try {
    await run();
  } finally {
    censusOn = false;
  }
  return Object.fromEntries([...calls].sort(([a], [b]) => a.localeCompare(b)));
}

/** Starts counting draw calls from zero. */
export function resetDraws(): void {
  webglCounters.draws = 0;
}
