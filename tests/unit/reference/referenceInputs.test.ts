// Proves renderReference takes material, light and the other scene values exactly as the component's props (presets,
// CSS strings, triples), refuses what the component refuses with a TypeError carrying the component's own sentence,
// and draws a mesh without normals with the normals the component's loader computes (creased at creaseAngle). It does
// not compare with the GPU (tests/visual/reference.spec.ts and referenceRandom.spec.ts do).
import { BoxGeometry, SphereGeometry } from 'three';
import { describe, expect, it } from 'vitest';
import { resolveProps } from '../../../packages/shading-viewports/src/props/resolveProps';
import { renderReference } from '../../../packages/shading-viewports/src/reference';
import { countDifferent, maxDifference } from './helpers';

const geometry = new SphereGeometry(1, 24, 13);
const SIZE = { width: 40, height: 32 } as const;

function distinctColours(pixels: Uint8ClampedArray): number {
  const seen = new Set<number>();
  for (let i = 0; i < pixels.length; i += 4) seen.add((pixels[i]! << 16) | (pixels[i + 1]! << 8) | pixels[i + 2]!);
  return seen.size;
}

describe('renderReference reads material and light as the component does', () => {
  it('takes a material of CSS colours (the all-black picture of the issue) as the numbers written', () => {
    const css = { ambient: '#1a1a1a', diffuse: 'rgb(60, 120, 200)', specular: '#cccccc', shininess: 24 };
    // The same numbers worked out by hand: each channel / 255, no colour-space conversion.
    const triples = {
      ambient: [26 / 255, 26 / 255, 26 / 255],
      diffuse: [60 / 255, 120 / 255, 200 / 255],
      specular: [204 / 255, 204 / 255, 204 / 255],
      shininess: 24,
    } as const;
    const a = renderReference({ geometry, model: 'phong', material: css, ...SIZE });
    const b = renderReference({ geometry, model: 'phong', material: triples, ...SIZE });
    expect(a).toEqual(b);
    expect(distinctColours(a)).toBeGreaterThan(50);
  });
  it('takes presets, a light colour as CSS or a triple, and a light given only its colour', () => {
    const named = renderReference({
      geometry,
      model: 'gouraud',
      material: 'ruby',
      light: { position: [-4, 1, 3], color: 'rgb(255, 128, 64)' },
      ...SIZE,
    });
    const triple = renderReference({
      geometry,
      model: 'gouraud',
      material: 'ruby',
      light: { position: [-4, 1, 3], color: [1, 128 / 255, 64 / 255] },
      ...SIZE,
    });
    expect(named).toEqual(triple);
    // The default position [3, 4, 5] applies when only the colour is given, as for the prop.
    expect(renderReference({ geometry, model: 'phong', light: { color: '#ffffff' }, ...SIZE })).toEqual(
      renderReference({ geometry, model: 'phong', light: { position: [3, 4, 5] }, ...SIZE }),
    );
  });
  const refused: [string, Record<string, unknown>][] = [
    ['an unknown preset', { material: 'cardboard' }],
    [
      'a material colour that is not one',
      { material: { ambient: 'nope', diffuse: '#fff', specular: '#fff', shininess: 8 } },
    ],
    ['a shininess of 0', { material: { ambient: '#000', diffuse: '#fff', specular: '#fff', shininess: 0 } }],
    ['a light position of two numbers', { light: { position: [1, 2] } }],
    ['a light colour that is not one', { light: { position: [1, 2, 3], color: 'blurple' } }],
    ['a zoom of -1', { zoom: -1 }],
    ['a background that is not a colour', { background: 'transparentish' }],
  ];
  for (const [what, props] of refused) {
    it(`refuses ${what} with a TypeError and the component's own sentence`, () => {
      const sentence = resolveProps(props).errors[0];
      expect(sentence).toBeDefined();
      expect(() => renderReference({ geometry, model: 'phong', ...SIZE, ...props } as never)).toThrow(TypeError);
      expect(() => renderReference({ geometry, model: 'phong', ...SIZE, ...props } as never)).toThrow(
        `renderReference: ${sentence}`,
      );
    });
  }
  it("takes the rotation prop's forms: one quaternion, or one per model (unnormalised, as the prop allows)", () => {
    const q = [0.2, 0.3, 0.1, 0.9] as const;
    const one = renderReference({ geometry: new BoxGeometry(1, 1, 1), model: 'flat', rotation: q, ...SIZE });
    expect(
      renderReference({
        geometry: new BoxGeometry(1, 1, 1),
        model: 'flat',
        rotation: { flat: q.map((x) => 3 * x) as never, phong: [0, 0, 0, 1] },
        ...SIZE,
      }),
    ).toEqual(one);
    expect(
      renderReference({ geometry: new BoxGeometry(1, 1, 1), model: 'phong', rotation: { flat: q }, ...SIZE }),
    ).toEqual(renderReference({ geometry: new BoxGeometry(1, 1, 1), model: 'phong', ...SIZE }));
  });
  it('refuses a rotation that is not a quaternion, a size that is not whole pixels and an unknown model, each with a sentence', () => {
    for (const rotation of [[0, 0, 0, 0], [0, 1], { toon: [0, 0, 0, 1] }]) {
      const sentence = resolveProps({ rotation }).errors[0];
      expect(() => renderReference({ geometry, model: 'phong', rotation: rotation as never, ...SIZE })).toThrow(
        new TypeError(`renderReference: ${sentence}`),
      );
    }
    expect(() => renderReference({ geometry, model: 'phong', width: 10.5, height: 8 })).toThrow(
      /width and height must be positive whole numbers/,
    );
    expect(() => renderReference({ geometry, model: 'toon' as never, ...SIZE })).toThrow(
      new TypeError(`renderReference: model must be one of 'flat', 'gouraud', 'phong', 'blinn-phong', got "toon"`),
    );
  });
});

describe('renderReference draws a mesh without normals with the normals the component computes', () => {
  it('a box without normals is creased at 60 degrees: the same picture as the box with its face normals', () => {
    // BoxGeometry's own normals are the faces' normals; the loader's creased normals must come out the same.
    const box = new BoxGeometry(1, 1, 1);
    const bare = box.clone();
    bare.deleteAttribute('normal');
    const rotation = [0.25, 0.35, 0.1, 0.9] as const;
    for (const model of ['gouraud', 'phong'] as const) {
      const given = renderReference({ geometry: box, model, rotation, ...SIZE });
      const computed = renderReference({ geometry: bare, model, rotation, ...SIZE });
      expect(maxDifference(given, computed), model).toBeLessThanOrEqual(1);
      // With every crease smoothed away the corners blend: a visibly different picture.
      const smooth = renderReference({ geometry: bare, model, rotation, creaseAngle: 180, ...SIZE });
      expect(countDifferent(given, smooth, 8), model).toBeGreaterThan(100);
    }
  });
  it('a sphere without normals gets smooth normals close to the true ones', () => {
    const fine = new SphereGeometry(1, 64, 32);
    const bare = fine.clone();
    bare.deleteAttribute('normal');
    const given = renderReference({ geometry: fine, model: 'phong', ...SIZE });
    const computed = renderReference({ geometry: bare, model: 'phong', ...SIZE });
    expect(countDifferent(given, computed, 3)).toBeLessThan(20);
    // recomputeNormals applies to a mesh that has normals, as the prop does: the box's own become smooth ones.
    const box = new BoxGeometry(1, 1, 1);
    const rotation = [0.25, 0.35, 0.1, 0.9] as const;
    expect(
      renderReference({ geometry: box, model: 'phong', rotation, recomputeNormals: true, creaseAngle: 180, ...SIZE }),
    ).toEqual(
      renderReference({
        geometry: (() => {
          const g = box.clone();
          g.deleteAttribute('normal');
          return g;
        })(),
        model: 'phong',
        rotation,
        creaseAngle: 180,
        ...SIZE,
      }),
    );
  });
});
