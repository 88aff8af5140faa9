import { blinnPhongModel } from './blinnPhong';
import { flatModel } from './flat';
import { gouraudModel } from './gouraud';
import { phongModel } from './phong';
import type { ShadingModelEntry } from './ShadingModelEntry';

/** Every shading model the package draws, one entry each, in the order lists of them are written. */
export const MODEL_REGISTRY = [flatModel, gouraudModel, phongModel, blinnPhongModel] as const;

/** A shading model's name: `'flat'` (per face), `'gouraud'` (per vertex), `'phong'` or `'blinn-phong'` (per fragment). */
export type ShadingModel = (typeof MODEL_REGISTRY)[number]['name'];

/** Every shading model's name, in registry order. */
export const SHADING_MODELS: readonly ShadingModel[] = MODEL_REGISTRY.map((entry) => entry.name);

/** The viewports shown when `models` is not given: the course's three, left to right flat, Gouraud, Phong. */
export const DEFAULT_MODELS: readonly ShadingModel[] = MODEL_REGISTRY.filter((entry) => entry.default).map(
  (entry) => entry.name,
);

/** Human names of the models, used for labels and `aria-label`s. */
export const SHADING_MODEL_LABELS = Object.fromEntries(
  MODEL_REGISTRY.map((entry) => [entry.name, entry.label]),
) as Readonly<Record<ShadingModel, string>>;

/** True when `value` is one of the shading model names. */
export function isShadingModel(value: unknown): value is ShadingModel {
  return typeof value === 'string' && (SHADING_MODELS as readonly string[]).includes(value);
}

/** The registry's entry of `model`. */
export function modelEntry(model: ShadingModel): ShadingModelEntry<ShadingModel> {
  return MODEL_REGISTRY.find((entry) => entry.name === model) as ShadingModelEntry<ShadingModel>;
}
