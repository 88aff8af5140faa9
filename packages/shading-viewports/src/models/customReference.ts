import type { AnyCustomShadingModel, ModelReference, ModelReferenceUniforms, OwnUniformValue } from './ModelDefinition';
import type { ReferenceShader, ReferenceUniforms } from './ReferenceShader';

/** A model's own uniforms by GLSL name: the declared values with `values` (the `uniforms` prop's for it) over them. */
export function ownUniformValues(
  model: AnyCustomShadingModel,
  values: Readonly<Record<string, OwnUniformValue>> = {},
): Record<string, OwnUniformValue> {
  return Object.fromEntries(model.uniforms.map((u) => [u.name, values[u.name] ?? u.value]));
}

/**
 * A custom model's reference (or one of its mistakes' references) as a reference shader: its `u` is the standard values
 * with the model's own uniforms by name. The two stages see one object per draw (made again only when the standard
 * values change), so a vertex costs no allocation.
 */
export function customReferenceShader(
  model: AnyCustomShadingModel,
  values?: Readonly<Record<string, OwnUniformValue>>,
  reference: ModelReference<object> | undefined = model.reference,
): ReferenceShader | undefined {
  if (!reference) return undefined;
  const own = ownUniformValues(model, values);
  let base: ReferenceUniforms | null = null;
  let merged = own as unknown as ModelReferenceUniforms<object>;
  const u = (standard: ReferenceUniforms) => {
    if (standard !== base) {
      base = standard;
      merged = { ...own, ...standard };
    }
    return merged;
  };
  return {
    usesNormals: reference.usesNormals ?? true,
    vertex: (positionEye, normalEye, standard) => reference.vertex(positionEye, normalEye, u(standard)),
    fragment: (varyings, faceNormal, standard) => reference.fragment(varyings, faceNormal, u(standard)),
  };
}
