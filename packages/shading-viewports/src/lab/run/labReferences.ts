import type { BufferGeometry } from 'three';
import type { Mistake } from '../../diagnosis/Mistake';
import { loadMesh } from '../../index';
import type { ShadingModel } from '../../models/shadingModels';
import { renderReferenceFrame } from '../../reference/renderReferenceFrame';
import type { ReferenceFrame, ReferenceOptions } from '../../reference/referenceTypes';
import { sceneInputsOf } from '../../props/sceneProps';
import { sceneKey, type ActiveScene } from '../scene/labScene';

/** The most frames kept (the correct ones and the mistakes' of the last few scenes). */
const KEPT_FRAMES = 64;

/** The lab's reference pictures: each scene's geometry loaded once, each frame drawn once per scene, model and size. */
export interface LabReferences {
  /** The mesh of `scene`, loaded and prepared as the component prepares it. */
  geometry(mesh: string): Promise<BufferGeometry>;
  /** The mesh if it has loaded, else null. */
  loaded(mesh: string): BufferGeometry | null;
  /** The reference renderer's options for `scene`, less model and size. */
  options(scene: ActiveScene, geometry: BufferGeometry): Omit<ReferenceOptions, 'model' | 'width' | 'height'>;
  /** The correct frame of `model` in `scene` at `width` × `height`. */
  frame(scene: ActiveScene, model: ShadingModel, width: number, height: number): Promise<ReferenceFrame>;
  /** A `render` for `diagnose` in `scene`: the correct frame or a mistake's, cached. */
  renderer(scene: ActiveScene): (options: ReferenceOptions, mistake: Mistake | null) => ReferenceFrame;
  dispose(): void;
}

export function createLabReferences(): LabReferences {
  const geometries = new Map<string, Promise<BufferGeometry>>();
  const done = new Map<string, BufferGeometry>();
  const frames = new Map<string, ReferenceFrame>();
  const keep = (key: string, make: () => ReferenceFrame): ReferenceFrame => {
    let frame = frames.get(key);
    if (frame) {
      frames.delete(key);
    } else {
      frame = make();
      if (frames.size >= KEPT_FRAMES) frames.delete(frames.keys().next().value as string);
    }
    frames.set(key, frame);
    return frame;
  };
  const geometry = (mesh: string) => {
    let loading = geometries.get(mesh);
    if (!loading) {
      loading = loadMesh(mesh);
      geometries.set(mesh, loading);
      // A mesh that failed may load another time (a network error): it is not kept.
      loading.then(
        (geometry) => done.set(mesh, geometry),
        () => geometries.delete(mesh),
      );
    }
    return loading;
  };
  const options = (scene: ActiveScene, mesh: BufferGeometry) =>
    ({ geometry: mesh, ...sceneInputsOf(scene), mode: scene.mode }) as Omit<
      ReferenceOptions,
      'model' | 'width' | 'height'
    >;
  return {
    geometry,
    loaded: (mesh) => done.get(mesh) ?? null,
    options,
    async frame(scene, model, width, height) {
      const mesh = await geometry(scene.mesh);
      return keep(sceneKey(scene, model, width, height), () =>
        renderReferenceFrame({ ...options(scene, mesh), model, width, height }),
      );
    },
    renderer(scene) {
      return (reference, mistake) =>
        keep(`${sceneKey(scene, reference.model, reference.width, reference.height)}:${mistake?.id ?? ''}`, () =>
          renderReferenceFrame(reference),
        );
    },
    dispose() {
      for (const loading of geometries.values())
        loading.then(
          (mesh) => mesh.dispose(),
          () => undefined,
        );
      geometries.clear();
      done.clear();
      frames.clear();
    },
  };
}
