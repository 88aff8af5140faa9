/** The three shading models of the course, in their default left-to-right order. */
export const SHADING_MODELS = ['flat', 'gouraud', 'phong'] as const;

/** A shading model: `'flat'` (per face), `'gouraud'` (per vertex) or `'phong'` (per fragment). */
export type ShadingModel = (typeof SHADING_MODELS)[number];

/** Human names of the models, used for labels and `aria-label`s. */
export const SHADING_MODEL_LABELS: Record<ShadingModel, string> = {
  flat: 'Flat',
  gouraud: 'Gouraud',
  phong: 'Phong',
};

/** True when `value` is one of the shading model names. */
export function isShadingModel(value: unknown): value is ShadingModel {
  return typeof value === 'string' && (SHADING_MODELS as readonly string[]).includes(value);
}
