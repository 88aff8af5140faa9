import { blinnPhongModel } from './blinnPhong';
import { customModel, onCustomModel } from './customModels';
export { customModel } from './customModels';
import { flatModel } from './flat';
import { gouraudModel } from './gouraud';
import { phongModel } from './phong';
import type { ShadingModelEntry } from './ShadingModelEntry';

/** Every built-in shading model, one entry each, in the order lists of them are written. */
export const MODEL_REGISTRY = [flatModel, gouraudModel, phongModel, blinnPhongModel] as const;

/** A built-in shading model's name: `'flat'` (per face), `'gouraud'` (per vertex), `'phong'` or `'blinn-phong'` (per fragment). */
export type BuiltInShadingModel = (typeof MODEL_REGISTRY)[number]['name'];

/**
 * A shading model's name: a built-in one (`'flat'`, `'gouraud'`, `'phong'`, `'blinn-phong'`), or the name of a model
 * made by `defineShadingModel` and registered (by `registerShadingModel`, or by being given to `models`).
 */
export type ShadingModel = BuiltInShadingModel | (string & {});

const BUILT_IN_NAMES: readonly string[] = MODEL_REGISTRY.map((entry) => entry.name);
const names: ShadingModel[] = MODEL_REGISTRY.map((entry) => entry.name);
const labels: Record<string, string> = Object.fromEntries(MODEL_REGISTRY.map((entry) => [entry.name, entry.label]));

/** Every shading model's name: the built-ins in registry order, then the registered ones (this list grows). */
export const SHADING_MODELS: readonly ShadingModel[] = names;

/** The viewports shown when `models` is not given: the course's three, left to right flat, Gouraud, Phong. */
export const DEFAULT_MODELS: readonly ShadingModel[] = MODEL_REGISTRY.filter((entry) => entry.default).map(
  (entry) => entry.name,
);

/** Human names of the models, used for labels and `aria-label`s (registered models are added). */
export const SHADING_MODEL_LABELS = labels as Readonly<Record<BuiltInShadingModel, string>> &
  Readonly<Record<string, string>>;

// A registered model joins the lists above, so every list of models read from them knows it.
onCustomModel((model) => {
  names.push(model.name);
  labels[model.name] = model.label;
});

/** True for a built-in model's name. */
export function isBuiltInModel(value: unknown): value is BuiltInShadingModel {
  return typeof value === 'string' && BUILT_IN_NAMES.includes(value);
}

/** True when `value` is the name of a built-in or registered shading model. */
export function isShadingModel(value: unknown): value is ShadingModel {
  return typeof value === 'string' && (BUILT_IN_NAMES.includes(value) || customModel(value) !== undefined);
}

/** The registry's entry of a built-in `model`; undefined for a registered one (read it with `customModel`). */
export function modelEntry(model: ShadingModel): ShadingModelEntry<BuiltInShadingModel> | undefined {
  return MODEL_REGISTRY.find((entry) => entry.name === model);
}
