import type { LabConfig } from './labConfig';
import type { LabScene } from './LabState';

/** Config scene `index` as the lab's editable scene (its size included); `old` when the config has no such scene. */
export function sceneFromConfig(config: LabConfig, index: number, old: LabScene): LabScene {
  const scene = config.scenes[index];
  if (!scene) return old;
  const light = (scene.light ?? {}) as { position?: [number, number, number]; color?: string };
  return {
    mesh: scene.mesh,
    width: scene.width,
    height: scene.height,
    light: { position: light.position ?? [3, 4, 5], color: (light.color as string | undefined) ?? '#ffffff' },
    material: (scene.material as LabScene['material'] | undefined) ?? 'gold',
    zoom: (scene.zoom as number | undefined) ?? 1,
    rotation: (scene.rotation as [number, number, number, number] | undefined) ?? [0, 0, 0, 1],
  };
}
