import type { ShadingModel } from '../models/shadingModels';
import type { ActiveScene } from './labScene';
import type { LabReferences } from './labReferences';
import type { ModelRun } from './LabModel';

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
}

const rgbAt = (data: ArrayLike<number>, width: number, x: number, y: number): [number, number, number] => {
  const i = 4 * (y * width + x);
  return [data[i] as number, data[i + 1] as number, data[i + 2] as number];
};

/** The values behind pixel (x, y) of `model`'s pictures, from its last verdict's frames; null before any. */
export function inspectLabPixel(model: ShadingModel, x: number, y: number, run: ModelRun | undefined, _scene: ActiveScene, _references: LabReferences): LabInspection | null {
  const frame = run?.frame;
  if (!frame || x < 0 || y < 0 || x >= frame.width || y >= frame.height || !Number.isInteger(x) || !Number.isInteger(y)) return null;
  const reference = rgbAt(frame.pixels, frame.width, x, y);
  const student = run.pixels && run.pixels.width === frame.width ? rgbAt(run.pixels.data, frame.width, x, y) : null;
  const difference = student ? Math.max(...student.map((v, c) => Math.abs(v - (reference[c] as number)))) : null;
  return { model, x, y, student, reference, difference };
}
