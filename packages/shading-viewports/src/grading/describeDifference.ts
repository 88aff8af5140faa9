import type { ShadingModel } from '../models/shadingModels';
import { renderReferenceFrame } from '../reference/renderReferenceFrame';
import type { ReferenceOptions } from '../reference/referenceTypes';
import type { DiagnoseOptions } from '../diagnosis/DiagnoseOptions';
import { partFrames } from '../diagnosis/partFrames';
import type { PixelsLike } from './compareWithReference';
import { referenceMask } from './referenceMask';
import { sameTriangleFor } from './tolerances';

/** A pixel differs when some channel is more than this many levels off; a part lies where it changes a pixel that much. */
const OFF = 4;
/** A part of the picture differs when this share of its pixels (and at least `MIN_PIXELS`) do. */
const SHARE = 0.05;
const MIN_PIXELS = 8;

type Part = 'highlight' | 'lit' | 'dark';
const maxOff = (a: ArrayLike<number>, b: ArrayLike<number>, p: number) =>
  Math.max(...[0, 1, 2].map((c) => Math.abs((a[4 * p + c] as number) - (b[4 * p + c] as number))));
const signed = (a: ArrayLike<number>, b: ArrayLike<number>, p: number) =>
  [0, 1, 2].reduce((s, c) => s + (a[4 * p + c] as number) - (b[4 * p + c] as number), 0);

/**
 * What differs between `picture` and the correct shading of the scene, in words that name no line of code: the
 * highlight (missing, brighter, dimmer), the lit side, the dark side (facing away from the light) or the overall level,
 * each brighter or darker. Said where no catalogued mistake is proved (`diagnose` null). The parts are found by drawing
 * the correct shading less its highlight and the ambient term alone. Null when no part differs.
 */
export function describeDifference(
  picture: PixelsLike,
  scene: Omit<ReferenceOptions, 'model' | 'width' | 'height'>,
  model: ShadingModel,
  options: DiagnoseOptions = {},
): string | null {
  const render = options.render ?? ((o: ReferenceOptions) => renderReferenceFrame(o));
  const base: ReferenceOptions = { ...scene, model, width: picture.width, height: picture.height };
  const correct = render(base, null).pixels;
  const parts = partFrames(base, model, render);
  const noHighlight = parts.noHighlight.pixels;
  const ambient = parts.ambientOnly.pixels;
  const mask = referenceMask(render(base, null), { sameTriangle: options.sameTriangle ?? sameTriangleFor(model) });
  const counts: Record<Part, { pixels: number; off: number; sum: number; missing: number; white: number }> = {
    highlight: { pixels: 0, off: 0, sum: 0, missing: 0, white: 0 },
    lit: { pixels: 0, off: 0, sum: 0, missing: 0, white: 0 },
    dark: { pixels: 0, off: 0, sum: 0, missing: 0, white: 0 },
  };
  for (let p = 0; p < mask.length; p++) {
    if (!mask[p]) continue;
    const part: Part =
      maxOff(correct, noHighlight, p) > OFF ? 'highlight' : maxOff(correct, ambient, p) <= OFF ? 'dark' : 'lit';
    const at = counts[part];
    at.pixels++;
    if (maxOff(picture.data, correct, p) <= OFF) continue;
    at.off++;
    at.sum += signed(picture.data, correct, p);
    if (maxOff(picture.data, noHighlight, p) <= OFF) at.missing++;
    if ([0, 1, 2].some((c) => (picture.data[4 * p + c] as number) >= 255)) at.white++;
  }
  const differs = (part: Part) => counts[part].off >= Math.max(MIN_PIXELS, SHARE * counts[part].pixels);
  const way = (part: Part) => (counts[part].sum > 0 ? 'brighter' : 'darker');
  const clipped = (part: Part) =>
    counts[part].white > counts[part].off / 2 && way(part) === 'brighter' ? ', clipped at white' : '';
  const said: string[] = [];
  if (differs('highlight')) {
    const h = counts.highlight;
    said.push(
      h.missing > h.off / 2 ? 'the highlight is missing' : `the highlight is ${h.sum > 0 ? 'brighter' : 'dimmer'}`,
    );
  }
  if (differs('lit') && differs('dark') && way('lit') === way('dark')) {
    said.push(`the overall level is ${way('lit')}${clipped('lit')}`);
  } else {
    if (differs('lit')) said.push(`the lit side is ${way('lit')}${clipped('lit')}`);
    if (differs('dark')) said.push(`the dark side (facing away from the light) is ${way('dark')}${clipped('dark')}`);
  }
  return said.length ? `What differs from the correct shading: ${said.join('; ')}.` : null;
}
