import type { Rgb } from '../core/materialPresets';
import { SHADING_MODELS, type ShadingModel } from '../models/shadingModels';

/** The debug views of one viewport; each is off unless asked for. */
export interface DebugViews {
  /** Eye-space normal as colour (N * 0.5 + 0.5) instead of the lighting, default: false. */
  normals: boolean;
  /** The triangles' edges drawn over the shaded mesh, default: false. */
  wireframe: boolean;
  /** The point light drawn as a small square at its world position, with a line to the model's centre, default: false. */
  light: boolean;
}

/** The `debug` prop: debug views per shading model, e.g. `{ phong: { normals: true } }`. */
export type DebugInput = Partial<Record<ShadingModel, Partial<DebugViews>>>;

/** Debug views of every model, as the store holds them. */
export type DebugState = Record<ShadingModel, DebugViews>;

/** The names of the debug views, in the order the panel lists them. */
export const DEBUG_VIEW_NAMES = ['normals', 'wireframe', 'light'] as const;

/** No debug view on. */
export const NO_DEBUG_VIEWS: DebugViews = { normals: false, wireframe: false, light: false };

/** Every model with no debug view on. */
export function noDebugState(): DebugState {
  return Object.fromEntries(SHADING_MODELS.map((model) => [model, NO_DEBUG_VIEWS])) as DebugState;
}

/**
 * The constant colours of the overlays, linear RGB in [0, 1] written to the canvas as they are: black edges and a
 * yellow light marker (no material preset lights to exactly either).
 */
export const DEBUG_COLORS: { wireframe: Rgb; light: Rgb } = { wireframe: [0, 0, 0], light: [1, 1, 0] };

/** Size of the light marker: its side is this fraction of the viewport's height (at zoom 1). */
export const LIGHT_MARKER_SIZE = 0.036;
