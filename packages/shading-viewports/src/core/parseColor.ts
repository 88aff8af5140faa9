import { Color, LinearSRGBColorSpace } from 'three';
import type { Rgb } from './materialPresets';

const HEX = /^#(?:[0-9a-f]{3}|[0-9a-f]{6})$/i;
const NUMBER = String.raw`\s*(\d+(?:\.\d+)?)\s*`;
const RGB_FUNCTION = new RegExp(`^rgb\\(${NUMBER},${NUMBER},${NUMBER}\\)$`, 'i');

/** A colour as a user may write it: a CSS colour string (`'#805533'`, `'rgb(128, 85, 51)'`, `'white'`) or an RGB triple in [0, 1]. */
export type ColorInput = string | readonly [number, number, number];

/**
 * Reads a colour exactly as written: `'#805533'` becomes (128, 85, 51) / 255, with no sRGB-to-linear conversion,
 * because the course's equation works on the numbers the user typed. Returns null for anything it cannot read.
 */
export function parseColor(input: unknown): Rgb | null {
  if (Array.isArray(input)) {
    if (input.length !== 3 || !input.every((c) => typeof c === 'number' && Number.isFinite(c) && c >= 0 && c <= 1)) {
      return null;
    }
    return [input[0], input[1], input[2]] as Rgb;
  }
  if (typeof input !== 'string') return null;
  const text = input.trim().toLowerCase();
  const rgbMatch = RGB_FUNCTION.exec(text);
  if (rgbMatch) {
    const channels = rgbMatch.slice(1, 4).map(Number);
    if (channels.some((c) => c > 255)) return null;
    return channels.map((c) => c / 255) as unknown as Rgb;
  }
  if (!HEX.test(text) && !Object.prototype.hasOwnProperty.call(Color.NAMES, text)) return null;
  // Declaring the string linear makes three take its numbers as they are.
  const color = new Color().setStyle(text, LinearSRGBColorSpace);
  return [color.r, color.g, color.b];
}

/** The `#rrggbb` form of an RGB triple, each channel rounded to the nearest of 256 levels. */
export function toHex(rgb: Rgb): string {
  return `#${rgb
    .map((c) =>
      Math.round(Math.min(1, Math.max(0, c)) * 255)
        .toString(16)
        .padStart(2, '0'),
    )
    .join('')}`;
}
