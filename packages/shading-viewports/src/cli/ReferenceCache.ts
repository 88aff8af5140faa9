import type { Mistake } from '../diagnosis/Mistake';
import type { ShadingModel } from '../models/shadingModels';
import type { ReferenceFrame, ReferenceOptions } from '../reference/referenceTypes';

/** The reference pictures of a class, each drawn once and written once as a PNG: the correct ones and the mistakes'. */
export interface ReferenceCache {
  /** The correct frame of scene `i` in `model` at the canvas's size, and its PNG's path in the results folder. */
  correct(i: number, model: ShadingModel, width: number, height: number): { frame: ReferenceFrame; file: string };
  /** A `render` for `diagnose` in scene `i`: the correct frame or a mistake's, cached. */
  renderer(i: number): (options: ReferenceOptions, mistake: Mistake | null) => ReferenceFrame;
  /** The PNG of a mistake's frame (written on first use), relative to the results folder. */
  mistakeFile(i: number, model: ShadingModel, mistake: Mistake, frame: ReferenceFrame): string;
  /** The scene's options for the reference, less model and size. */
  sceneOptions(i: number): Omit<ReferenceOptions, 'model' | 'width' | 'height'>;
}
