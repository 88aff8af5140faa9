import type { ShadingModel } from '../../models/shadingModels';
import type { ReferenceFrame, ReferenceOptions } from '../../reference/referenceTypes';
import { inspectPixel } from './inspectPixel';
import type { PixelInspection } from './PixelInspection';
import type { LabReferences } from '../run/labReferences';
import type { ModelRun } from '../run/ModelRun';

/** What the inspector shows for one pixel of a model's pictures. */
export interface LabInspection {
  model: ShadingModel;
  x: number;
  y: number;
  /** The student's colour there (0–255), null before a picture. */
  student: [number, number, number] | null;
  /** The reference's colour there (0–255). */
  reference: [number, number, number];
  /** The largest channel difference. */
  difference: number | null;
  /**
   * What the reference computed there: the triangle, its corners, the barycentric weights (the slides' area ratios
   * and the perspective-correct ones the picture uses), N, L, V, R (H), N·L, R·V (N·H), the terms, and for Gouraud
   * the corners' colours and their blend; null over the background.
   */
  pixel: PixelInspection | null;
}

// The options each frame was drawn with, made once per frame: inspectPixel prepares its scene once per options object,
// so a pointer moving over one picture reuses it instead of preparing the mesh again at every move.
const optionsOfFrame = new WeakMap<ReferenceFrame, ReferenceOptions>();

const rgbAt = (data: ArrayLike<number>, width: number, x: number, y: number): [number, number, number] => {
  const i = 4 * (y * width + x);
  return [data[i] as number, data[i + 1] as number, data[i + 2] as number];
};

/** The values behind pixel (x, y) of `model`'s pictures (canvas pixels, row 0 at the top), from its last verdict's frames; null before any or outside. */
export function inspectLabPixel(
  model: ShadingModel,
  x: number,
  y: number,
  run: ModelRun | undefined,
  references: LabReferences,
): LabInspection | null {
  const frame = run?.frame;
  const scene = run?.scene;
  if (
    !frame ||
    !scene ||
    !Number.isInteger(x) ||
    !Number.isInteger(y) ||
    x < 0 ||
    y < 0 ||
    x >= frame.width ||
    y >= frame.height
  )
    return null;
  const reference = rgbAt(frame.pixels, frame.width, x, y);
  const student = run.pixels && run.pixels.width === frame.width ? rgbAt(run.pixels.data, frame.width, x, y) : null;
  const difference = student ? Math.max(...student.map((v, c) => Math.abs(v - (reference[c] as number)))) : null;
  const geometry = references.loaded(scene.mesh);
  let options = optionsOfFrame.get(frame);
  if (!options && geometry) {
    options = { ...references.options(scene, geometry), model, width: frame.width, height: frame.height };
    optionsOfFrame.set(frame, options);
  }
  const pixel = options ? inspectPixel(options, frame, x, y) : null;
  return { model, x, y, student, reference, difference, pixel };
}
