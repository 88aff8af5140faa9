import type { ShadingModel } from '../models/shadingModels';
import type { ReferenceFrame } from '../reference/referenceTypes';
import { compareWithReference, type PixelsLike, type ReferenceComparison } from './compareWithReference';
import { differencePicture } from './differencePicture';
import { referenceMask } from './referenceMask';
import { sameTriangleFor, type Tolerances } from './tolerances';

/** One model's verdict in one scene: the comparison's numbers, and the heat map of report.html and the lab. */
export interface SceneVerdict extends ReferenceComparison {
  model: ShadingModel;
  /** The scene's name. */
  scene: string;
  width: number;
  height: number;
  /** The heat map: RGBA, the picture's size. */
  difference: Uint8Array;
}

/**
 * The student's picture against the reference frame of the same scene and size, as `npx shading-viewports grade` and
 * the lab both judge it: the same mask, limits and statistics (flat shading leaves out pixels next to another
 * triangle). A scene whose mask keeps too few pixels to judge (`judged` false, `notJudged` says why in a student's
 * words) is never "fail": its `passed` is true, so that it costs no points in the CLI and fails nothing in the lab.
 */
export function sceneVerdict(
  model: ShadingModel,
  scene: string,
  pixels: PixelsLike,
  frame: ReferenceFrame,
  tolerances: Tolerances,
): SceneVerdict {
  const sameTriangle = sameTriangleFor(model);
  const mask = referenceMask(frame, { sameTriangle });
  const comparison = compareWithReference(pixels, frame, { ...tolerances, mask, sameTriangle });
  const { width, height } = frame;
  const difference = differencePicture(width, height, pixels.data, frame.pixels, mask, tolerances.tolerance);
  // A scene not judged is never a failure: it counts as passed (no points lost), `judged` false and `notJudged` why.
  const passed = comparison.passed || !comparison.judged;
  return { ...comparison, passed, model, scene, width, height, difference };
}
