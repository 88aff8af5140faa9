import type { PhongMaterial, Rgb } from '../core/materialPresets';
import { resolveProps, type NormalMatrixMode } from '../props/resolveProps';
import type { ReferenceOptions } from './referenceTypes';

/** The scene values of a reference picture, each one valid. */
export interface ReferenceInputs {
  material: PhongMaterial;
  lightPosition: readonly [number, number, number];
  lightColor: Rgb;
  background: Rgb;
  zoom: number;
  scale: readonly [number, number, number];
  normalMatrix: NormalMatrixMode;
}

/**
 * Reads `material`, `light`, `background`, `zoom`, `scale` and `normalMatrix` exactly as `<ShadingViewports>` reads
 * its props of those names (its own validation, so presets, CSS colours and [r, g, b] triples all work), and throws a
 * TypeError with the component's sentence for anything it would refuse: a reference is never drawn from a value the
 * component would have replaced by its default. The one place that knows the shape of `resolveProps`' result.
 */
export function referenceInputs(options: Pick<ReferenceOptions, 'material' | 'light' | 'background' | 'zoom' | 'scale' | 'normalMatrix'>): ReferenceInputs {
  const { material, light, background, zoom, scale, normalMatrix } = options;
  const { resolved, errors } = resolveProps({ material, light, background, zoom, scale, normalMatrix });
  if (errors.length > 0) throw new TypeError(`renderReference: ${errors.join('; ')}`);
  return {
    material: resolved.material,
    lightPosition: resolved.lightPosition,
    lightColor: resolved.lightColor,
    background: resolved.background,
    zoom: resolved.zoom,
    scale: resolved.scale,
    normalMatrix: resolved.normalMatrix,
  };
}
