// The names the figure needs before any picture: its own, and the keys sentence every viewport's name ends with (the
// rest of a viewport's name, describeView, is loaded with the first viewport).
import { SHADING_MODEL_LABELS, type ShadingModel } from '../models/shadingModels';

/** How to turn and reset the view, at the end of every name. */
export const VIEW_KEYS_SENTENCE = 'Drag or use the arrow keys to turn it; double-click, Home or 0 resets it.';

/** The figure's name when the page gives no `label`: "Flat, Gouraud and Phong shading of the teapot". */
export function describeFigure(models: readonly ShadingModel[], mesh: string): string {
  const labels = models.map((model) => SHADING_MODEL_LABELS[model] ?? model);
  const list = labels.length > 1 ? `${labels.slice(0, -1).join(', ')} and ${labels[labels.length - 1]}` : labels[0];
  return `${list ?? 'No'} shading of ${mesh}`;
}

/** A viewport's name until describeView has loaded: its model, the mesh and the keys. */
export function shortViewName(model: ShadingModel, mesh: string): string {
  return `${SHADING_MODEL_LABELS[model] ?? model} shading of ${mesh}. ${VIEW_KEYS_SENTENCE}`;
}
