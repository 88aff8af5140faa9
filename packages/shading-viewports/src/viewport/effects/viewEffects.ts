import type { ShadingState } from '../../store/createShadingStore';
import { debugEffect } from './debugEffect';
import { definesEffect } from './definesEffect';
import { materialEffect } from './materialEffect';
import { meshEffect } from './meshEffect';
import type { ViewEffect, ViewParts } from './ViewEffect';
import { backgroundEffect, rotationEffect, scaleEffect, zoomEffect } from './viewTransformEffects';

/** Every effect of the store on a viewport, in the order they run: the material first, as the others draw with it. */
export const VIEW_EFFECTS: readonly ViewEffect[] = [
  materialEffect,
  meshEffect,
  debugEffect,
  definesEffect,
  scaleEffect,
  rotationEffect,
  zoomEffect,
  backgroundEffect,
];

/** Runs the effects whose fields changed from `previous` to `state` (all of them without `previous`). */
export function applyViewEffects(view: ViewParts, state: ShadingState, previous: ShadingState | null): void {
  for (const effect of VIEW_EFFECTS) {
    if (!previous || effect.reads.some((key) => state[key] !== previous[key])) effect.apply(view, state);
  }
}
