import type { PhongMaterial, Rgb } from '../core/materialPresets';
import type { ShadingModel } from '../models/shadingModels';
import { resolveProps, type NormalMatrixMode } from '../props/resolveProps';
import type { ReferenceOptions } from './referenceTypes';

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
}

/**
 * Reads `material`, `light`, `background`, `zoom`, `scale`, `normalMatrix` and `rotation` exactly as
 * `<ShadingViewports>` reads its props of those names (its own validation: presets, CSS colours and [r, g, b] triples,
 * one quaternion or one per model), and throws a TypeError with the component's sentence for anything it would
 * refuse: a reference is never drawn from a value the component would have replaced by its default. The one place
 * that knows the shape of `resolveProps`' result.
 */
export function referenceInputs(
  model: ShadingModel,
  options: Pick<ReferenceOptions, 'material' | 'light' | 'background' | 'zoom' | 'scale' | 'normalMatrix' | 'rotation'>,
): ReferenceInputs {
  const { material, light, background, zoom, scale, normalMatrix, rotation } = options;
  const { resolved, errors } = resolveProps({ material, light, background, zoom, scale, normalMatrix, rotation });
  if (errors.length > 0) throw new TypeError(`renderReference: ${errors.join('; ')}`);
  return {
    material: resolved.material,
    lightWorld: resolved.light.position,
    lightColor: resolved.light.color,
    background: resolved.background,
    zoom: resolved.zoom,
    scale: resolved.scale,
    normalMatrix: resolved.normalMatrix,
    rotation: resolved.rotation[model],
  };
}
