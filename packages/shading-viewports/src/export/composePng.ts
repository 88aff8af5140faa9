import type { CapturedImage } from '../store/createShadingStore';
import { SHADING_MODEL_LABELS, type ShadingModel } from '../models/shadingModels';
import { ERROR_COLORS } from '../core/viewConstants';

// The composing half of the PNG export, loaded on the first export (exportPng.ts captures the pixels at call time).

/** Where one viewport and its label go in the exported picture, in image pixels. */
export interface ExportCell {
  x: number;
  y: number;
  width: number;
  height: number;
  /** Baseline-left position of the label text, and its font size. */
  label: { x: number; y: number; fontSize: number };
}

/** The exported picture's size and where each viewport goes in it. */
export interface ExportLayout {
  width: number;
  height: number;
  /** Width of the opaque black gap between neighbouring viewports. */
  gap: number;
  cells: ExportCell[];
}

// As on screen (Viewport.tsx and ShadingViewports.tsx): 2 px between the viewports, the label 8 px from the left,
// 6 px from the top, 12 px type with a line height of 1.2. CSS pixels, multiplied by the picture's pixels per CSS pixel.
const GAP = 2;
const LABEL_LEFT = 8;
const LABEL_TOP = 6;
const LABEL_FONT = 12;
const LABEL_LINE = 1.2;

/**
 * The layout of the exported PNG: the viewports left to right, top-aligned, `GAP` CSS pixels apart, each label where
 * the page puts it. `pixelRatio` is the pictures' pixels per CSS pixel (the canvas's pixel ratio times the scale).
 */
export function exportLayout(sizes: readonly { width: number; height: number }[], pixelRatio: number): ExportLayout {
  const gap = sizes.length > 1 ? Math.round(GAP * pixelRatio) : 0;
  const fontSize = LABEL_FONT * pixelRatio;
  const cells: ExportCell[] = [];
  let x = 0;
  for (const size of sizes) {
    // The text's baseline sits about 0.8 of the font size below the top of its line box (half-leading included).
    const baseline = LABEL_TOP * pixelRatio + ((LABEL_LINE - 1) / 2) * fontSize + 0.8 * fontSize;
    cells.push({
      x,
      y: 0,
      width: size.width,
      height: size.height,
      label: { x: x + LABEL_LEFT * pixelRatio, y: baseline, fontSize },
    });
    x += size.width + gap;
  }
  return { width: Math.max(0, x - gap), height: Math.max(0, ...sizes.map((s) => s.height)), gap, cells };
}

/**
 * Draws the captured viewports side by side into one 2D canvas, with their labels and, over a viewport whose student
 * shader failed, its message as the page shows it; encodes it as PNG.
 */
export async function composePng(
  images: readonly CapturedImage[],
  models: readonly ShadingModel[],
  labels: boolean,
  errors: readonly (string | null)[] = [],
): Promise<Blob> {
  const pixelRatio = images[0]?.pixelRatio ?? 1;
  const layout = exportLayout(images, pixelRatio);
  const canvas = document.createElement('canvas');
  canvas.width = Math.max(1, layout.width);
  canvas.height = Math.max(1, layout.height);
  const context = canvas.getContext('2d');
  if (!context) throw new Error('toPNG: this browser gives no 2D canvas to compose the picture in');
  context.fillStyle = '#000';
  context.fillRect(0, 0, canvas.width, canvas.height);
  images.forEach((image, i) => {
    const cell = layout.cells[i] as ExportCell;
    context.putImageData(
      new ImageData(image.data as Uint8ClampedArray<ArrayBuffer>, image.width, image.height),
      cell.x,
      cell.y,
    );
  });
  images.forEach((_image, i) => {
    const message = errors[i];
    if (message) drawErrorBox(context, layout.cells[i] as ExportCell, message, pixelRatio);
  });
  if (labels) {
    // The on-screen label: semi-bold 12 px, light grey, a soft dark shadow under it.
    context.fillStyle = '#f2f2f2';
    context.shadowColor = '#000';
    context.shadowOffsetY = pixelRatio;
    context.shadowBlur = 2 * pixelRatio;
    images.forEach((_image, i) => {
      const { label } = layout.cells[i] as ExportCell;
      context.font = `600 ${label.fontSize}px system-ui, sans-serif`;
      context.fillText(SHADING_MODEL_LABELS[models[i] as ShadingModel] ?? String(models[i]), label.x, label.y);
    });
  }
  return new Promise((resolve, reject) => {
    canvas.toBlob(
      (blob) => (blob ? resolve(blob) : reject(new Error('toPNG: the browser could not encode the PNG'))),
      'image/png',
    );
  });
}

// As the page's error box (ShadingViewports.tsx): 6 px from the sides and bottom, 26 px from the top, 6 × 8 px
// padding, 11 px monospace type with a line height of 1.35, light red on dark red with a red border.
const BOX = { side: 6, top: 26, paddingX: 8, paddingY: 6, font: 11, line: 1.35 };

/** A failed viewport's message in the box the page shows over it, wrapped to its width and cut at its bottom. */
function drawErrorBox(context: CanvasRenderingContext2D, cell: ExportCell, message: string, pixelRatio: number): void {
  const px = (v: number) => v * pixelRatio;
  const x = cell.x + px(BOX.side);
  const y = cell.y + px(BOX.top);
  const width = cell.width - 2 * px(BOX.side);
  const height = cell.height - px(BOX.top) - px(BOX.side);
  if (width <= 0 || height <= 0) return;
  context.save();
  context.fillStyle = ERROR_COLORS.shaderBackground;
  context.fillRect(x, y, width, height);
  context.strokeStyle = ERROR_COLORS.border;
  context.lineWidth = pixelRatio;
  context.strokeRect(x + pixelRatio / 2, y + pixelRatio / 2, width - pixelRatio, height - pixelRatio);
  context.beginPath();
  context.rect(x, y, width, height);
  context.clip();
  context.fillStyle = ERROR_COLORS.text;
  context.font = `${px(BOX.font)}px ui-monospace, SFMono-Regular, Menlo, Consolas, monospace`;
  context.textBaseline = 'top';
  const lineHeight = px(BOX.font * BOX.line);
  const room = width - 2 * px(BOX.paddingX);
  let line = 0;
  for (const text of wrapLines(context, message, room)) {
    const top = y + px(BOX.paddingY) + line * lineHeight;
    if (top > y + height) break;
    context.fillText(text, x + px(BOX.paddingX), top);
    line++;
  }
  context.restore();
}

/** The message's lines, each broken where it would pass `room` (at a space when there is one, as pre-wrap does). */
function wrapLines(context: CanvasRenderingContext2D, message: string, room: number): string[] {
  const out: string[] = [];
  for (const paragraph of message.split('\n')) {
    let rest = paragraph;
    while (rest.length > 0 && context.measureText(rest).width > room) {
      let cut = rest.length;
      while (cut > 1 && context.measureText(rest.slice(0, cut)).width > room) cut--;
      const space = rest.lastIndexOf(' ', cut);
      if (space > 0) cut = space + 1;
      out.push(rest.slice(0, cut));
      rest = rest.slice(cut);
    }
    out.push(rest);
  }
  return out;
}
