import type { Color, Object3D, PerspectiveCamera } from 'three';
import type { ShadingModel } from '../../models/shadingModels';
import type { StudentMaterial } from '../../programs/StudentMaterial';
import type { ShadingState } from '../../store/createShadingStore';
import type { ShadingUniforms } from '../../props/uniformTable';
import type { buildScene } from '../buildScene';

/** What the effects of one viewport write to: its scene's objects and the few values its frames read. */
export interface ViewParts extends ReturnType<typeof buildScene> {
  model: ShadingModel;
  slot: number;
  uniforms: ShadingUniforms;
  camera: PerspectiveCamera | null;
  clearColor: Color;
  /** The student program's material in this canvas, made when its prepared program changes. */
  student: StudentMaterial | null;
  /** True while the code of student materials loads: nothing is drawn, and no frame counts as showing the props. */
  waiting: boolean;
  /** The hook that writes a student program's bound uniforms before each of its draws. */
  writeBound: Object3D['onBeforeRender'];
}

/**
 * What a change of the store does to one viewport, for one concern: the store fields it reads (it runs when one of
 * them changed, and at the view's first sync) and how it writes the scene. An effect writes the scene only, never
 * the store.
 */
export interface ViewEffect {
  reads: readonly (keyof ShadingState)[];
  apply(view: ViewParts, state: ShadingState): void;
}
