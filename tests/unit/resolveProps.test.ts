// Proves that props are read as documented (defaults, colours taken as written, presets) and that every bad value
// gets a sentence naming the prop. It does not render anything.
import { describe, expect, it } from 'vitest';
import { MATERIAL_PRESETS } from '../../packages/shading-viewports/src/core/materialPresets';
import { parseColor, toHex } from '../../packages/shading-viewports/src/core/parseColor';
import { resolveProps } from '../../packages/shading-viewports/src/props/resolveProps';

describe('parseColor', () => {
  it('takes hex colours as written, with no sRGB conversion', () => {
    expect(parseColor('#805533')).toEqual([128 / 255, 85 / 255, 51 / 255]);
    expect(parseColor('rgb(128, 85, 51)')).toEqual([128 / 255, 85 / 255, 51 / 255]);
    expect(parseColor('#fff')).toEqual([1, 1, 1]);
    expect(parseColor('white')).toEqual([1, 1, 1]);
    expect(toHex([128 / 255, 85 / 255, 51 / 255])).toBe('#805533');
  });
  it('refuses what it cannot read', () => {
    for (const bad of ['', 'nope', '#12345', 'rgb(300, 0, 0)', 42, null, [1, 2], [0, 0, 2]])
      expect(parseColor(bad)).toBeNull();
  });
});

describe('resolveProps', () => {
  it('defaults: three models, gold, light at (3,4,5) white, zoom 1', () => {
    const { resolved, errors } = resolveProps({});
    expect(errors).toEqual([]);
    expect(resolved.models).toEqual(['flat', 'gouraud', 'phong']);
    expect(resolved.material).toEqual({ ...MATERIAL_PRESETS.gold, name: 'gold' });
    expect(resolved.light).toEqual({ position: [3, 4, 5], color: [1, 1, 1] });
    expect(resolved.zoom).toBe(1);
  });
  it('reads a custom material', () => {
    const { resolved, errors } = resolveProps({
      material: { ambient: '#000000', diffuse: [0.5, 0.25, 0], specular: '#ffffff', shininess: 8 },
    });
    expect(errors).toEqual([]);
    expect(resolved.material).toEqual({
      ambient: [0, 0, 0],
      diffuse: [0.5, 0.25, 0],
      specular: [1, 1, 1],
      shininess: 8,
      name: 'custom',
    });
  });
  it('names each bad prop and keeps a default for it', () => {
    const { resolved, errors } = resolveProps({
      models: ['flat', 'toon'],
      material: 'unobtainium',
      light: { position: [1, Number.NaN, 2], color: 'blurple' },
      zoom: -1,
      background: 'transparent-ish',
    });
    expect(resolved.models).toEqual(['flat']);
    expect(errors.join('\n')).toMatch(/unknown shading model "toon"/);
    expect(errors.join('\n')).toMatch(/material "unobtainium" is not a preset; use one of gold, bronze/);
    expect(errors.join('\n')).toMatch(/light\.position must be three finite numbers/);
    expect(errors.join('\n')).toMatch(/light\.color must be a CSS colour/);
    expect(errors.join('\n')).toMatch(/zoom must be a positive number/);
    expect(errors.join('\n')).toMatch(/background must be a CSS colour/);
    expect(errors).toHaveLength(6);
  });
  it('refuses an empty models array', () => {
    expect(resolveProps({ models: [] }).errors[0]).toMatch(/models must be a non-empty array/);
  });
});
