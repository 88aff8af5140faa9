import type { ReferenceShader } from '../models/ReferenceShader';
import { modelEntry, type ShadingModel } from '../models/shadingModels';
import { normalize, vec3At } from '../models/vectors';
import type { MistakeChoices } from './MistakeChoices';
import { variantLighting } from './variantLighting';

/**
 * A model's reference shader with a mistake's choices, built on its registry entry (whether it reads normals, and its
 * vertex stage where the lighting stays per fragment): where the lighting runs is the entry's (flat: per face with
 * `faceNormal`; Gouraud: per vertex; Phong and Blinn-Phong: per fragment), unless `perVertex` moves a per-fragment
 * model's lighting to the vertices.
 */
export function variantShader(model: ShadingModel, choices: MistakeChoices): ReferenceShader {
  const entry = modelEntry(model);
  if (!entry) throw new TypeError(`variantShader: ${model} is not a built-in shading model`);
  const lighting = variantLighting({ halfVector: model === 'blinn-phong', ...choices });
  const renormalize = choices.renormalize ?? true;
  if (model === 'flat') {
    return {
      usesNormals: false,
      vertex: entry.reference.vertex,
      fragment: (v, faceNormal, u) => lighting(faceNormal, vec3At(v, 0), u.lightEye, u.material, u.lightColor),
    };
  }
  if (model === 'gouraud' || choices.perVertex) {
    return {
      usesNormals: true,
      vertex: (positionEye, normalEye, u) => [
        ...lighting(normalize(normalEye), positionEye, u.lightEye, u.material, u.lightColor),
      ],
      fragment: (v) => vec3At(v, 0),
    };
  }
  return {
    usesNormals: true,
    vertex: entry.reference.vertex,
    fragment: (v, _faceNormal, u) =>
      lighting(
        renormalize ? normalize(vec3At(v, 3)) : vec3At(v, 3),
        vec3At(v, 0),
        u.lightEye,
        u.material,
        u.lightColor,
      ),
  };
}
