import { sameData } from '../../props/describe';
import { SCENE_PROP_NAMES, sceneInputsOf, type SceneInputs } from '../../props/sceneProps';
import type { LabState } from '../state/LabState';
import type { LabConfig } from '../state/labConfig';
import type { ActiveScene } from './labScene';
import { sceneFromConfig } from '../state/sceneFromConfig';

/** The name of a verdict on the lab's own scene (no config, or one that could not be read). */
export const LAB_SCENE_NAME = 'lab scene';

/**
 * The scene the pictures show. Without a config: the state's scene, named "lab scene". With one: config scene
 * `sceneIndex` at the config's size (whatever size the state says), with its scale, normal matrix, background and any
 * other prop that changes the picture (props/sceneProps.ts); the
 * mesh, light, material, zoom and turn are the state's (the controls change them). It carries the config scene's name
 * while those equal the config's, and "<name> (changed in the lab)" once they differ, so that a verdict's name always
 * describes the scene it was computed on.
 */
export function activeScene(state: LabState, config: LabConfig | null): ActiveScene {
  const configured = config?.scenes[state.sceneIndex];
  const { mesh, light, material, zoom, rotation } = state.scene;
  const scene: ActiveScene = {
    name: LAB_SCENE_NAME,
    mesh,
    light,
    material,
    zoom,
    rotation,
    width: state.scene.width,
    height: state.scene.height,
  };
  if (state.scene.mode === 'colors') scene.mode = 'colors';
  if (!config || !configured) return scene;
  const given = sceneFromConfig(config, state.sceneIndex, state.scene);
  const same =
    state.scene.mode !== 'colors' &&
    sameData(
      [mesh, light, material, zoom, rotation],
      [given.mesh, given.light, given.material, given.zoom, given.rotation],
    );
  scene.name = same ? configured.name : `${configured.name} (changed in the lab)`;
  scene.width = configured.width;
  scene.height = configured.height;
  // What the lab's own scene does not edit, the config scene sets: any other prop that changes the picture.
  const inputs = sceneInputsOf(configured);
  const own: SceneInputs = scene;
  for (const name of SCENE_PROP_NAMES)
    if (own[name] === undefined && inputs[name] !== undefined) own[name] = inputs[name];
  return scene;
}
