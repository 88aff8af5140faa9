import type { Diagnosis } from '../../diagnosis/Diagnosis';
import type { CompileMark } from '../editor/compileMarks';
import type { ShaderCompileError } from '../../index';
import type { ShadingModel } from '../../models/shadingModels';
import type { ReferenceFrame } from '../../reference/referenceTypes';
import type { ActiveScene } from '../scene/labScene';
import type { RgbaImage, SceneVerdict } from '../../grading';

/** What the lab knows of one model's program now. */
export interface ModelRun {
  /** `compiling` from new text until its picture or its error is shown; `unavailable` without WebGL (nothing of the student's can run). */
  status: 'compiling' | 'ok' | 'error' | 'unavailable';
  error: ShaderCompileError | null;
  /** The last good picture of the student's program and the verdict on it (kept, marked out of date, after an error). */
  pixels: RgbaImage | null;
  frame: ReferenceFrame | null;
  verdict: SceneVerdict | null;
  /** The picture is of an older program or scene than the one shown now. */
  stale: boolean;
  /** The scene the verdict is for (its key), and the scene itself. */
  sceneKey: string | null;
  scene: ActiveScene | null;
  /** For a failing verdict, the catalogued mistake the picture clearly matches (the grader's diagnosis), once found; null when none does. */
  diagnosis: Diagnosis | null;
  /** For a failing verdict with no catalogued mistake, what differs (`describeDifference`, the CLI's sentence), once found; else null. */
  difference: string | null;
  /** The driver's warnings on the program that drew the picture (it compiled and linked): marked, never "does not compile". */
  warnings: CompileMark[];
}

/** A model's run before anything is known. */
export const EMPTY_RUN: ModelRun = {
  status: 'compiling',
  error: null,
  pixels: null,
  frame: null,
  verdict: null,
  stale: false,
  sceneKey: null,
  scene: null,
  diagnosis: null,
  difference: null,
  warnings: [],
};

/** Each model's run. */
export type ModelRuns = Partial<Record<ShadingModel, ModelRun>>;
