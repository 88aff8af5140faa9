import type { CapturedImage, ShadingStore } from '../store/createShadingStore';
import type { ShadingModel } from '../models/shadingModels';
import type { EmbedCode, EmbedCodeOptions } from './embedCode';

/** Options of `toPNG`. */
export interface ExportPngOptions {
  /** Resolution as a multiple of the canvases' own (each viewport is drawn again at that size), default: 1. */
  scale?: number;
  /** Writes each viewport's model name in its top-left corner, as on screen, default: true. */
  labels?: boolean;
}

/** What a `<ShadingViewports ref={…}>` ref holds. */
export interface ShadingViewportsHandle {
  /** One PNG of all viewports side by side, left to right, each drawn again at `scale` times its canvas resolution. */
  toPNG(options?: ExportPngOptions): Promise<Blob>;
  /**
   * The figure as it is now (its props, what the panel changed, each viewport's rotation) as `{ html, iframe, jsx }`
   * and the `attributes` they carry; a mesh given as a File or an object is named in a comment of each snippet.
   */
  embedCode(options?: EmbedCodeOptions): EmbedCode;
}

/** Checks the options of `toPNG`; returns the scale and whether to label, or throws a TypeError naming the problem. */
export function resolveExportOptions(options: unknown): { scale: number; labels: boolean } {
  if (options === undefined) return { scale: 1, labels: true };
  if (typeof options !== 'object' || options === null)
    throw new TypeError(`toPNG: options must be { scale?, labels? }, got ${String(options)}`);
  const { scale = 1, labels = true } = options as Record<string, unknown>;
  if (typeof scale !== 'number' || !Number.isFinite(scale) || scale <= 0)
    throw new TypeError(
      `toPNG: scale must be a positive number (1 = the canvas resolution), got ${JSON.stringify(scale)}`,
    );
  if (typeof labels !== 'boolean')
    throw new TypeError(`toPNG: labels must be true or false, got ${JSON.stringify(labels)}`);
  return { scale, labels };
}

/**
 * The export of one instance: every viewport drawn again by its own canvas at `scale` times its resolution and read
 * back in this very task, then put side by side, a failed student shader's message over its viewport as on the page. Rejects when a viewport has no canvas at the moment (one released
 * while scrolled off screen, say) or the options are bad.
 */
export async function exportViewportsPng(
  store: ShadingStore,
  models: readonly ShadingModel[],
  options?: ExportPngOptions,
): Promise<Blob> {
  const { scale, labels } = resolveExportOptions(options);
  const images: CapturedImage[] = [];
  models.forEach((model, slot) => {
    const capture = store.captureOf(slot);
    if (!capture)
      throw new Error(`toPNG: the ${model} viewport has no canvas right now (not mounted, or released off screen)`);
    images.push(capture(scale));
  });
  const { shaderErrors } = store.getState();
  const errors = models.map((model) => shaderErrors[model]?.message ?? null);
  // The composing code loads on the first export; the pixels above were read in this very call.
  const { composePng } = await import('./composePng');
  return composePng(images, models, labels, errors);
}
