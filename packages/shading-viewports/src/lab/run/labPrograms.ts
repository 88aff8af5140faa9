import type { StudentProgram } from '../../index';
import type { ShadingModel } from '../../models/shadingModels';
import { ownSource } from '../../programs/emptySource';
import { mergeBindings } from '../../grading/mergeBindings';
import type { ShaderBindings } from '../../props/bindingVocabulary';
import type { LabConfig } from '../scene/labConfig';
import type { ActiveScene } from '../scene/labScene';
import type { LabState } from '../state/LabState';

/** Each model's program as the viewports get it: the student's text (`ownSource`), the config's bindings with the student's over them. */
export type Programs = Partial<Record<ShadingModel, StudentProgram>>;

/** The programs of `state`; a model whose text and bindings did not change keeps its object (it is not compiled again). */
export function programsOf(
  state: Pick<LabState, 'sources' | 'bindings' | 'models'>,
  configBindings: ShaderBindings | null,
  previous: Programs,
): Programs {
  const bindings = configBindings ? mergeBindings(configBindings, state.bindings) : state.bindings;
  const next: Programs = {};
  for (const model of state.models) {
    const sources = state.sources[model];
    if (!sources) continue;
    const old = previous[model];
    // A source of no code is an error of its own, never a verdict on the package's shaders drawn in its place.
    const vertexShader = ownSource(sources.vertexShader, 'vertex', sources.fragmentShader);
    const fragmentShader = ownSource(sources.fragmentShader, 'fragment', sources.vertexShader);
    const same =
      old &&
      old.vertexShader === vertexShader &&
      old.fragmentShader === fragmentShader &&
      JSON.stringify(old.bindings) === JSON.stringify(bindings);
    next[model] = same ? old : { vertexShader, fragmentShader, bindings };
  }
  return next;
}

/** The scene the pictures show: the lab's, with what only a config scene sets (scale, normal matrix, background). */
export function activeScene(state: LabState, config: LabConfig | null): ActiveScene {
  const configured = config?.scenes[state.sceneIndex];
  const { mesh, light, material, zoom, rotation, width, height } = state.scene;
  const scene: ActiveScene = {
    name: configured?.name ?? 'lab scene',
    mesh,
    light,
    material,
    zoom,
    rotation,
    width,
    height,
  };
  if (state.scene.mode === 'colors') scene.mode = 'colors';
  if (configured) {
    if (configured.scale !== undefined) scene.scale = configured.scale;
    if (configured.normalMatrix !== undefined) scene.normalMatrix = configured.normalMatrix;
    if (configured.background !== undefined) scene.background = configured.background;
  }
  return scene;
}

/** A config scene as the lab's editable scene. */
export function sceneFromConfig(config: LabConfig, index: number, old: LabState['scene']): LabState['scene'] {
  const scene = config.scenes[index];
  if (!scene) return old;
  const light = (scene.light ?? {}) as { position?: [number, number, number]; color?: string };
  return {
    mesh: scene.mesh,
    width: scene.width,
    height: scene.height,
    light: { position: light.position ?? [3, 4, 5], color: (light.color as string | undefined) ?? '#ffffff' },
    material: (scene.material as LabState['scene']['material'] | undefined) ?? 'gold',
    zoom: (scene.zoom as number | undefined) ?? 1,
    rotation: (scene.rotation as [number, number, number, number] | undefined) ?? [0, 0, 0, 1],
  };
}
