import { customReferenceShader } from '../models/customReference';
import type { OwnUniformValue } from '../models/ModelDefinition';
import { customModel, type ShadingModel } from '../models/shadingModels';
import type { ReferenceOptions } from '../reference/referenceTypes';
import type { Mistake } from './Mistake';
import { variantShader } from './variantShader';

/**
 * The reference renderer's options that draw `mistake` in `model` (a variant shader, and the light or normal
 * transform it gets wrong), to spread over a scene's options; null when the mistake is not one of that model's. A
 * model of a course's own is drawn wrong only by its own mistakes' variant references (with the scene's `uniforms` of
 * it); the built-in choices change the built-in models' programs.
 */
export function mistakeOptions(
  mistake: Mistake,
  model: ShadingModel,
  uniforms?: Readonly<Record<string, OwnUniformValue>>,
): Pick<ReferenceOptions, 'shader' | 'lightTransform' | 'normalMatrix'> | null {
  if (mistake.models && !mistake.models.includes(model)) return null;
  const custom = customModel(model);
  if (custom || mistake.reference) {
    const shader = custom && mistake.reference && customReferenceShader(custom, uniforms, mistake.reference);
    return shader ? { shader } : null;
  }
  const { lightSpace, normalMatrix, ...shading } = mistake.choices;
  const options: Pick<ReferenceOptions, 'shader' | 'lightTransform' | 'normalMatrix'> = {
    shader: variantShader(model, shading),
  };
  if (lightSpace === 'world') options.lightTransform = 'none';
  if (normalMatrix) options.normalMatrix = normalMatrix;
  return options;
}
