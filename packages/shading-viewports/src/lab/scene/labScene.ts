import type { ShadingModel } from '../../models/shadingModels';
import type { LabScene } from '../state/LabState';

/**
 * The scene the lab's pictures show now, as the component's props and the reference renderer's options: the lab's own
 * scene, or a grading config's (which may also set scale, the normal matrix and the background).
 */
export interface ActiveScene {
  /** The name verdicts carry: the config scene's, or "lab scene". */
  name: string;
  mesh: string;
  width: number;
  height: number;
  light: LabScene['light'];
  material: unknown;
  zoom: number;
  rotation: LabScene['rotation'];
  scale?: unknown;
  normalMatrix?: unknown;
  background?: unknown;
  /** `'colors'`: the vertex colours blended (no program of the student's is drawn). */
  mode?: 'colors';
}

/** The props of `<ShadingViewports>` that draw `scene`. */
export function sceneProps(scene: ActiveScene) {
  const props: Record<string, unknown> = {
    light: scene.light,
    material: scene.material,
    zoom: scene.zoom,
    rotation: scene.rotation,
  };
  for (const key of ['scale', 'normalMatrix', 'background', 'mode'] as const)
    if (scene[key] !== undefined) props[key] = scene[key];
  return props;
}

/** A string that is equal exactly when two scenes draw the same picture of `model` at `width` × `height`. */
export function sceneKey(scene: ActiveScene, model: ShadingModel, width: number, height: number): string {
  const { mesh, light, material, zoom, rotation, scale, normalMatrix, background, mode } = scene;
  return JSON.stringify([
    model,
    width,
    height,
    mesh,
    light,
    material,
    zoom,
    rotation,
    scale ?? null,
    normalMatrix ?? null,
    background ?? null,
    mode ?? null,
  ]);
}
