import type { ShadingStore } from './createShadingStore';
import type { ShadingUniforms } from '../props/uniformTable';
import { createShadingUniforms, writeShadingUniforms } from './shadingUniforms';

// Loaded with the renderer (only what draws on the GPU needs uniforms): one set per instance, made by its first viewport.
const byStore = new WeakMap<ShadingStore, ShadingUniforms>();

/**
 * The uniforms every viewport of the instance shares, written from its store now and on each change (one write serves
 * all its materials); made on first use and kept as long as the store.
 */
export function uniformsOf(store: ShadingStore): ShadingUniforms {
  let uniforms = byStore.get(store);
  if (!uniforms) {
    const made = createShadingUniforms();
    writeShadingUniforms(made, store.getState());
    store.subscribe((state, previous) => state.version !== previous.version && writeShadingUniforms(made, state));
    byStore.set(store, made);
    uniforms = made;
  }
  return uniforms;
}
