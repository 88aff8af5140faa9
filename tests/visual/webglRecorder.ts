// Records, from outside the package, every WebGL context a page creates (HTMLCanvasElement and OffscreenCanvas) and,
// per context, the buffers it still holds (with the bytes handed to bufferData) and its programs. Installed with
// addInitScript, so the wrappers are in place before any script of the page runs. Asserts nothing by itself.
import type { Page } from '@playwright/test';

/** What the page has created, as recordWebGl counts it. */
export interface WebGlSummary {
  /** WebGL / WebGL2 contexts created since the page loaded (a context asked for twice counts once). */
  created: number;
  /** Most contexts alive at once. */
  maxLive: number;
  /** Contexts alive now (not lost). */
  live: number;
  /** Per context: its kind, antialias attribute, canvas type and whether it is lost now. */
  contexts: Array<{ kind: string; antialias: boolean | null; canvas: 'html' | 'offscreen'; lost: boolean }>;
  /** Bytes held by the buffers of live contexts (the last bufferData of each buffer not deleted). */
  bufferBytes: number;
  /** Buffers and programs of live contexts, not deleted. */
  buffers: number;
  programs: number;
}

/** Installs the recorder on every page load of `page`; read it with webglSummary. */
export async function recordWebGl(page: Page) {
  await page.addInitScript(() => {
    type Gl = WebGLRenderingContext | WebGL2RenderingContext;
    interface Entry {
      kind: string;
      canvas: 'html' | 'offscreen';
      lost: boolean;
      buffers: Map<WebGLBuffer, number>;
      programs: Set<WebGLProgram>;
      bound: Map<number, WebGLBuffer | null>;
    }
    const entries = new Map<Gl, Entry>();
    const record = { entries, created: 0, maxLive: 0 };
    (window as unknown as { __webgl: typeof record }).__webgl = record;
    const liveCount = () => [...entries.entries()].filter(([gl, entry]) => !entry.lost && !gl.isContextLost()).length;
    const isWebGl = (context: unknown): context is Gl =>
      context instanceof WebGLRenderingContext ||
      (typeof WebGL2RenderingContext !== 'undefined' && context instanceof WebGL2RenderingContext);

    type GetContext = (this: EventTarget, kind: string, ...rest: unknown[]) => unknown;
    const wrapGetContext = (proto: { getContext: unknown }, canvas: 'html' | 'offscreen') => {
      const original = proto.getContext as GetContext;
      proto.getContext = function (this: EventTarget, kind: string, ...rest: unknown[]) {
        const context = original.call(this, kind, ...rest);
        if (isWebGl(context) && !entries.has(context)) {
          const entry: Entry = { kind, canvas, lost: false, buffers: new Map(), programs: new Set(), bound: new Map() };
          entries.set(context, entry);
          record.created++;
          // What a lost context held is gone with it; a restored one starts empty.
          this.addEventListener('webglcontextlost', () => {
            entry.lost = true;
            entry.buffers.clear();
            entry.programs.clear();
          });
          this.addEventListener('webglcontextrestored', () => {
            entry.lost = false;
            record.maxLive = Math.max(record.maxLive, liveCount());
          });
          record.maxLive = Math.max(record.maxLive, liveCount());
        }
        return context;
      };
    };
    wrapGetContext(HTMLCanvasElement.prototype, 'html');
    if (typeof OffscreenCanvas !== 'undefined') wrapGetContext(OffscreenCanvas.prototype, 'offscreen');

    const byteSize = (data: unknown, srcOffset?: number, length?: number): number => {
      if (typeof data === 'number') return data;
      if (ArrayBuffer.isView(data)) {
        const perElement = (data as unknown as { BYTES_PER_ELEMENT?: number }).BYTES_PER_ELEMENT ?? 1;
        if (length !== undefined && length > 0) return length * perElement;
        return data.byteLength - (srcOffset ?? 0) * perElement;
      }
      if (data instanceof ArrayBuffer) return data.byteLength;
      return 0;
    };
    const protos = [
      WebGLRenderingContext.prototype,
      ...(typeof WebGL2RenderingContext !== 'undefined' ? [WebGL2RenderingContext.prototype] : []),
    ];
    for (const proto of protos) {
      const methods = proto as unknown as Record<string, (this: Gl, ...args: unknown[]) => unknown>;
      const wrap = (name: string, after: (gl: Gl, entry: Entry, args: unknown[], result: unknown) => void) => {
        const original = methods[name]!;
        methods[name] = function (this: Gl, ...args: unknown[]) {
          const result = original.apply(this, args);
          const entry = entries.get(this);
          if (entry && !entry.lost && !this.isContextLost()) after(this, entry, args, result);
          return result;
        };
      };
      wrap('bindBuffer', (_gl, entry, [target, buffer]) =>
        entry.bound.set(target as number, (buffer as WebGLBuffer | null) ?? null),
      );
      wrap('bufferData', (_gl, entry, [target, data, , srcOffset, length]) => {
        const buffer = entry.bound.get(target as number);
        if (buffer)
          entry.buffers.set(buffer, byteSize(data, srcOffset as number | undefined, length as number | undefined));
      });
      wrap('deleteBuffer', (_gl, entry, [buffer]) => {
        if (buffer) entry.buffers.delete(buffer as WebGLBuffer);
      });
      wrap('createProgram', (_gl, entry, _args, program) => {
        if (program) entry.programs.add(program as WebGLProgram);
      });
      wrap('deleteProgram', (_gl, entry, [program]) => {
        if (program) entry.programs.delete(program as WebGLProgram);
      });
    }
  });
}

/** What the recorder has seen so far. */
export async function webglSummary(page: Page): Promise<WebGlSummary> {
  return page.evaluate(() => {
    type Entry = {
      kind: string;
      canvas: 'html' | 'offscreen';
      lost: boolean;
      buffers: Map<WebGLBuffer, number>;
      programs: Set<WebGLProgram>;
    };
    const record = (
      window as unknown as { __webgl: { entries: Map<WebGLRenderingContext, Entry>; created: number; maxLive: number } }
    ).__webgl;
    const all = [...record.entries.entries()];
    const live = all.filter(([gl, entry]) => !entry.lost && !gl.isContextLost());
    return {
      created: record.created,
      maxLive: record.maxLive,
      live: live.length,
      contexts: all.map(([gl, entry]) => ({
        kind: entry.kind,
        antialias: gl.getContextAttributes()?.antialias ?? null,
        canvas: entry.canvas,
        lost: entry.lost || gl.isContextLost(),
      })),
      bufferBytes: live.reduce((sum, [, entry]) => sum + [...entry.buffers.values()].reduce((a, b) => a + b, 0), 0),
      buffers: live.reduce((sum, [, entry]) => sum + entry.buffers.size, 0),
      programs: live.reduce((sum, [, entry]) => sum + entry.programs.size, 0),
    };
  });
}

/**
 * Loses every live recorded context with WEBGL_lose_context, as a GPU reset or the browser would, and, after
 * `restoreAfterMs`, restores them (as the browser does when the page asked for it by preventing the default of
 * webglcontextlost). Resolves with the number of contexts lost once restoreContext has been called on them; the page
 * keeps them in `__webgl.lostByTest`.
 */
export async function loseAndRestoreContexts(page: Page, restoreAfterMs: number): Promise<number> {
  return page.evaluate(async (delay) => {
    const record = (
      window as unknown as {
        __webgl: { entries: Map<WebGLRenderingContext, unknown>; lostByTest?: WebGLRenderingContext[] };
      }
    ).__webgl;
    const extensions: WEBGL_lose_context[] = [];
    // The contexts lost here (not the page's own probe, lost by the package on purpose), for a check that they came back.
    record.lostByTest = [];
    for (const gl of record.entries.keys()) {
      if (gl.isContextLost()) continue;
      const extension = gl.getExtension('WEBGL_lose_context');
      if (!extension) continue;
      extension.loseContext();
      extensions.push(extension);
      record.lostByTest.push(gl);
    }
    await new Promise((resolve) => setTimeout(resolve, delay));
    for (const extension of extensions) extension.restoreContext();
    return extensions.length;
  }, restoreAfterMs);
}
