import { differencePicture } from '../../diagnosis/differencePicture';
import type { ShadingModel } from '../../models/shadingModels';
import type { ReferenceFrame } from '../../reference/referenceTypes';
import { compareWithReference, type PixelsLike } from '../../testing/compareWithReference';
import { referenceMask } from '../../testing/referenceMask';

/** The limits of a verdict: the grading CLI's (`tolerances` of a grading config). */
export interface LabTolerances {
  tolerance: number;
  maxMeanError: number;
  maxOffFraction: number;
  minComparedFraction: number;
}

/** The CLI's default limits (a config without `tolerances`). */
export const DEFAULT_TOLERANCES: LabTolerances = {
  tolerance: 2,
  maxMeanError: 1,
  maxOffFraction: 0.005,
  minComparedFraction: 0.04,
};

/** One model's verdict in one scene, in the grader's numbers. */
export interface LabVerdict {
  model: ShadingModel;
  /** The scene's name. */
  scene: string;
  meanError: number;
  offFraction: number;
  worstError: number;
  compared: number;
  passed: boolean;
  /** Why it failed, one sentence per limit (the CLI's). */
  failures: string[];
  width: number;
  height: number;
  /** The heat map of report.html: RGBA, the picture's size. */
  difference: Uint8Array;
}

/**
 * The student's picture against the reference frame of the same scene and size, exactly as `npx shading-viewports
 * grade` compares them (the same mask, limits and statistics; flat shading leaves out pixels next to another triangle).
 */
export function labVerdict(
  model: ShadingModel,
  scene: string,
  pixels: PixelsLike,
  frame: ReferenceFrame,
  tolerances: LabTolerances,
): LabVerdict {
  const sameTriangle = model === 'flat';
  const comparison = compareWithReference(pixels, frame, { sameTriangle, ...tolerances });
  const mask = referenceMask(frame, { sameTriangle });
  const difference = differencePicture(
    frame.width,
    frame.height,
    pixels.data,
    frame.pixels,
    mask,
    tolerances.tolerance,
  );
  const { meanError, offFraction, worstError, compared, passed, failures } = comparison;
  return {
    model,
    scene,
    meanError,
    offFraction,
    worstError,
    compared,
    passed,
    failures,
    width: frame.width,
    height: frame.height,
    difference,
  };
}
