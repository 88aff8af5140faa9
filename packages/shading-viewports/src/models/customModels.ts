// The models a page made with defineShadingModel and used or registered: the open part of the registry. This file
// imports nothing of the package, so the registry (shadingModels.ts) can read it without a cycle.
import type { AnyCustomShadingModel } from './ModelDefinition';

const registered = new Map<string, AnyCustomShadingModel>();
let listener: ((model: AnyCustomShadingModel) => void) | undefined;

/** The registered model of `name`, if there is one. */
export function customModel(name: string): AnyCustomShadingModel | undefined {
  return registered.get(name);
}

/** Every registered model, in the order they were registered. */
export function customModels(): readonly AnyCustomShadingModel[] {
  return [...registered.values()];
}

/**
 * Adds `model` to the registry; registering the same object again does nothing, another model of a name taken throws.
 * Returns whether it was new.
 */
export function addCustomModel(model: AnyCustomShadingModel): boolean {
  const known = registered.get(model.name);
  if (known === model) return false;
  if (known)
    throw new Error(
      `shading-viewports: a shading model named "${model.name}" is already registered; give this one another name`,
    );
  registered.set(model.name, model);
  listener?.(model);
  return true;
}

/** Calls `follow` after each new registration (the registry's lists follow it; one follower a page). */
export function onCustomModel(follow: (model: AnyCustomShadingModel) => void): void {
  listener = follow;
}
