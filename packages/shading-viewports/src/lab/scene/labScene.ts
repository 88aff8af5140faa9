import type { ShadingModel } from '../../models/shadingModels';
import { SCENE_PROP_NAMES, sceneInputsOf, type SceneInputs } from '../../props/sceneProps';
import type { LabScene } from '../state/LabState';

/**
 * The scene the lab's pictures show now, as the component's props and the reference renderer's options: the lab's own
 * scene, or a grading config's, which may set any other prop that changes the picture (props/sceneProps.ts).
 */
export interface ActiveScene extends SceneInputs {
  /** The name verdicts carry: the config scene's, or "lab scene". */
  name: string;
  mesh: string;
  width: number;
  height: number;
  light: LabScene['light'];
  material: unknown;
  zoom: number;
  rotation: LabScene['rotation'];
  /** `'colors'`: the vertex colours blended (no program of the student's is drawn). */
  mode?: 'colors';
}

/** The props of `<ShadingViewports>` that draw `scene`: every prop of the scene it sets, and its mode. */
export function sceneProps(scene: ActiveScene): Record<string, unknown> {
  const props: Record<string, unknown> = sceneInputsOf(scene);
  if (scene.mode !== undefined) props.mode = scene.mode;
  return props;
}

/** A string that is equal exactly when two scenes draw the same picture of `model` at `width` × `height`. */
export function sceneKey(scene: ActiveScene, model: ShadingModel, width: number, height: number): string {
  const props = SCENE_PROP_NAMES.map((name) => scene[name] ?? null);
  return JSON.stringify([model, width, height, scene.mesh, ...props, scene.mode ?? null]);
}
