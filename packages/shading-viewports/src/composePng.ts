import type { CapturedImage } from './createShadingStore';
import { SHADING_MODEL_LABELS, type ShadingModel } from './shadingModels';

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
    cells.push({ x, y: 0, width: size.width, height: size.height, label: { x: x + LABEL_LEFT * pixelRatio, y: baseline, fontSize } });
    x += size.width + gap;
  }
  return { width: Math.max(0, x - gap), height: Math.max(0, ...sizes.map((s) => s.height)), gap, cells };
}

/** Draws the captured viewports side by side into one 2D canvas, with their labels, and encodes it as PNG. */
export async function composePng(images: readonly CapturedImage[], models: readonly ShadingModel[], labels: boolean): Promise<Blob> {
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
    context.putImageData(new ImageData(image.data as Uint8ClampedArray<ArrayBuffer>, image.width, image.height), cell.x, cell.y);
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
      context.fillText(SHADING_MODEL_LABELS[models[i] as ShadingModel], label.x, label.y);
    });
  }
  return new Promise((resolve, reject) => {
    canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('toPNG: the browser could not encode the PNG'))), 'image/png');
  });
}
