import { useState } from 'react';
import type { ShadingModel } from '../../models/shadingModels';
import { sceneKey, type ActiveScene } from '../scene/labScene';

/**
 * `scene`, or the object given before it while both draw the same picture of `model` under the same name (sceneKey at
 * the scene's size), so that a change elsewhere in the state (typing) does not count as a new scene.
 */
export function useStableScene(scene: ActiveScene, model: ShadingModel): ActiveScene {
  const [stable, setStable] = useState(scene);
  if (
    stable !== scene &&
    (stable.name !== scene.name ||
      sceneKey(stable, model, stable.width, stable.height) !== sceneKey(scene, model, scene.width, scene.height))
  ) {
    setStable(scene);
    return scene;
  }
  return stable;
}
