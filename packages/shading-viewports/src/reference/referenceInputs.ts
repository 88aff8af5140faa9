import type { PhongMaterial, Rgb } from '../core/materialPresets';
import type { ReferenceUniforms } from '../models/ReferenceShader';
import type { ShadingModel } from '../models/shadingModels';
import { resolveProps, type NormalMatrixMode, type ResolvedProps } from '../props/resolveProps';
import { SCENE_PROP_NAMES, sceneInputsOf, type SceneInputs } from '../props/sceneProps';
import { specOf } from '../props/propTable';
import type { ModelUniforms } from '../props/modelUniformsProp';

/** The scene values of a reference picture, each one valid. */
export interface ReferenceInputs {
  material: PhongMaterial;
  lightWorld: readonly [number, number, number];
  lightColor: Rgb;
  background: Rgb;
  zoom: number;
  scale: readonly [number, number, number];
  normalMatrix: NormalMatrixMode;
  /** The model's rotation, a unit quaternion [x, y, z, w]. */
  rotation: readonly [number, number, number, number];
  /**
   * What the scene's other props do to the reference shaders' uniforms (their table entries' `scene.reference`), each
   * bound to its value, in table order.
   */
  effects: ((uniforms: ReferenceUniforms) => ReferenceUniforms)[];
  /** The own uniforms of models made by `defineShadingModel` (the `uniforms` prop), by model and GLSL name. */
  modelUniforms: ModelUniforms;
}

/**
 * Reads the props of the scene (every prop the table marks as changing the picture: `material`, `light`, `background`,
 * `zoom`, `scale`, `normalMatrix`, `rotation`, …) exactly as `<ShadingViewports>` reads its props of those names (its
 * own validation: presets, CSS colours and [r, g, b] triples, one quaternion or one per model), and throws a TypeError
 * with the component's sentence for anything it would refuse: a reference is never drawn from a value the component
 * would have replaced by its default. The one place that knows the shape of `resolveProps`' result.
 */
export function referenceInputs(model: ShadingModel, options: SceneInputs): ReferenceInputs {
  const { resolved, errors } = resolveProps(sceneInputsOf(options));
  if (errors.length > 0) throw new TypeError(`renderReference: ${errors.join('; ')}`);
  const effects: ReferenceInputs['effects'] = [];
  for (const name of SCENE_PROP_NAMES) {
    const effect = specOf(name).scene?.reference;
    const value = (resolved as Record<string, unknown>)[name];
    if (effect) effects.push((uniforms) => effect(value, uniforms));
  }
  const scene: Pick<ResolvedProps, (typeof SCENE_PROP_NAMES)[number]> = resolved;
  return {
    material: scene.material,
    lightWorld: scene.light.position,
    lightColor: scene.light.color,
    background: scene.background,
    zoom: scene.zoom,
    scale: scene.scale,
    normalMatrix: scene.normalMatrix,
    rotation: scene.rotation[model] ?? [0, 0, 0, 1],
    modelUniforms: scene.uniforms,
    effects,
  };
}
