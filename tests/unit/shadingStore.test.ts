// Proves the store's parts that the debug views, student shaders and the export rely on: each such change bumps the
// version (so data-ready waits for it), and a canvas that unmounts late cannot unregister its replacement's capture.
import { describe, expect, it } from 'vitest';
import {
  createShadingStore,
  type ViewportCapture,
} from '../../packages/shading-viewports/src/store/createShadingStore';

describe('shading store', () => {
  it('starts with no debug view, no student shader, no shader error', () => {
    const state = createShadingStore().getState();
    expect(state.debug.phong).toEqual({ normals: false, wireframe: false, light: false });
    expect(state.studentShaders).toEqual({});
    expect(state.shaderErrors).toEqual({});
  });
  it('bumps the version on each debug or shader change', () => {
    const store = createShadingStore();
    const { debug } = store.getState();
    store.change({ debug: { ...debug, flat: { ...debug.flat, wireframe: true } } });
    expect(store.getState().version).toBe(1);
    store.change({ studentShaders: {}, shaderErrors: {} });
    expect(store.getState().version).toBe(2);
  });
  it('keeps one capture per slot; an old canvas unregistering does not remove the new one', () => {
    const store = createShadingStore();
    const image = { width: 1, height: 1, data: new Uint8ClampedArray(4), pixelRatio: 1 };
    const first: ViewportCapture = () => image;
    const second: ViewportCapture = () => image;
    const unregisterFirst = store.registerCapture(0, first);
    const unregisterSecond = store.registerCapture(0, second);
    unregisterFirst();
    expect(store.captureOf(0)).toBe(second);
    unregisterSecond();
    expect(store.captureOf(0)).toBeUndefined();
    expect(store.getState().version).toBe(0);
  });
});
