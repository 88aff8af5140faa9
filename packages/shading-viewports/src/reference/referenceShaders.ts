import { MODEL_REGISTRY, type BuiltInShadingModel, type ShadingModel } from '../models/shadingModels';
import type { ReferenceShader } from '../models/ReferenceShader';

export type { ReferenceShader, ReferenceUniforms } from '../models/ReferenceShader';

/**
 * Every model's reference shader, from its registry entry; only *where* the lighting equation runs differs between
 * them (and, for Blinn-Phong, the highlight's vector), the equation is `core/lightingEquation.ts` each time.
 */
export const REFERENCE_SHADERS = Object.fromEntries(
  MODEL_REGISTRY.map((entry) => [entry.name, entry.reference]),
) as Readonly<Record<BuiltInShadingModel, ReferenceShader>> &
  Readonly<Record<ShadingModel, ReferenceShader | undefined>>;
