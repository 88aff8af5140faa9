// Proves the reference renderer's colors mode draws the vertex colours blended as the contract says: the colour
// triangle's centroid and corners worked out by hand, every pixel of a steeply tilted quad against an independent ray
// caster (and the affine blend told apart from it), and its refusals. It does not prove the GPU agrees
// (tests/visual/colors.spec.ts compares the two).
import { BufferAttribute, BufferGeometry } from 'three';
import { describe, expect, it } from 'vitest';
import { loadMesh } from '../../../packages/shading-viewports/src/mesh/loadMesh';
import { readMesh, renderReferenceFrame } from '../../../packages/shading-viewports/src/reference';
import { expectedColor } from '../../oracles/expectedColor';
import { rgbAt } from './helpers';

/** A quad from (−1, −1, 1) to (1, 1, −3): its far edge is much further away, so perspective bends its blend. */
function tiltedQuad(): BufferGeometry {
  const geometry = new BufferGeometry();
  geometry.setAttribute(
    'position',
    new BufferAttribute(new Float32Array([-1, -1, 1, 1, -1, 1, 1, 1, -3, -1, 1, -3]), 3),
  );
  geometry.setAttribute('color', new BufferAttribute(new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1]), 3));
  geometry.setIndex([0, 1, 2, 0, 2, 3]);
  return geometry;
}

describe('renderReferenceFrame, mode "colors"', () => {
  it("the colour triangle's centroid is (1/3, 1/3, 1/3) and each corner its own colour, worked out by hand", async () => {
    const geometry = await loadMesh('color-triangle');
    // The corners lie on the unit circle: (0, 1), (±√3/2, −1/2). The bounding box's centre is (0, 1/4) and the
    // farthest corner from it is at √(3/4 + 9/16) = 1.145644, so the component draws the triangle moved by −(0, 1/4)
    // and scaled by 1/1.145644: the centroid (the origin) comes to (0, −0.218218) at eye depth 3. With fov 45° the
    // view's half height there is 3 · tan(22.5°) = 1.242641, so the centroid is at NDC y = −0.175608, row
    // (1 + 0.175608) / 2 · 101 = 59.37 of a 101-pixel-high image, the centre of row 59 (59.5) is 0.13 pixel below it,
    // and the column is the middle one (50). The triangle is 1.5 / 1.145644 / 1.242641 · 50.5 = 53.2 pixels high,
    // so 0.13 pixel moves red by 0.13 / 53.2 · 255 = 0.6 of a level: (85, 85, 85) within one level.
    const frame = renderReferenceFrame({ geometry, model: 'phong', mode: 'colors', width: 101, height: 101 });
    for (const channel of rgbAt(frame.pixels, 101, 50, 59))
      expect(Math.abs(channel - 85), `centroid ${rgbAt(frame.pixels, 101, 50, 59)}`).toBeLessThanOrEqual(1);
    // The corners on screen: the top one at row (1 − (1 − 0.25) / 1.145644 / 1.242641) / 2 · 101 = 23.9, the bottom
    // ones at row (1 + 0.75 / 1.145644 / 1.242641) / 2 · 101 = 77.1, columns 50.5 ± 0.866025 / 1.145644 / 1.242641 · 50.5.
    const half = (0.866025 / 1.145644 / 1.242641) * 50.5;
    const near = [
      { x: 50, y: 26, colour: [255, 0, 0] },
      { x: Math.floor(50.5 - half) + 3, y: 75, colour: [0, 255, 0] },
      { x: Math.floor(50.5 + half) - 3, y: 75, colour: [0, 0, 255] },
    ];
    for (const { x, y, colour } of near) {
      const pixel = rgbAt(frame.pixels, 101, x, y);
      pixel.forEach((channel, k) =>
        expect(Math.abs(channel - colour[k]!), `pixel (${x}, ${y}) ${pixel} near ${colour}`).toBeLessThanOrEqual(30),
      );
    }
    // The same picture whatever the model: colours are unlit.
    expect(renderReferenceFrame({ geometry, model: 'flat', mode: 'colors', width: 101, height: 101 }).pixels).toEqual(
      frame.pixels,
    );
  });

  it('every pixel inside a steeply tilted quad is the ray-cast blend, within a level; the affine blend is not', () => {
    const geometry = tiltedQuad();
    const [width, height] = [201, 161];
    const frame = renderReferenceFrame({ geometry, model: 'phong', mode: 'colors', width, height });
    const affine = renderReferenceFrame({
      geometry,
      model: 'phong',
      mode: 'colors',
      width,
      height,
      interpolation: 'affine',
    });
    let compared = 0;
    let worst = 0;
    let worstAffine = 0;
    for (let y = 1; y < height - 1; y++) {
      for (let x = 1; x < width - 1; x++) {
        // Inside: the pixel and its eight neighbours all hit the quad (no silhouette pixel, whose coverage may differ).
        const around = [-1, 0, 1].flatMap((dy) => [-1, 0, 1].map((dx) => frame.triangle[(y + dy) * width + x + dx]!));
        if (around.some((t) => t < 0)) continue;
        const expected = expectedColor(geometry, width, height, x, y);
        if (!expected) continue;
        compared++;
        const got = rgbAt(frame.pixels, width, x, y);
        const flat = rgbAt(affine.pixels, width, x, y);
        for (let k = 0; k < 3; k++) {
          worst = Math.max(worst, Math.abs(got[k]! - expected[k]!));
          worstAffine = Math.max(worstAffine, Math.abs(flat[k]! - expected[k]!));
        }
      }
    }
    expect(compared).toBeGreaterThan(2000);
    expect(worst, 'largest difference from the ray-cast blend').toBeLessThanOrEqual(1);
    expect(worstAffine, 'the affine blend is told apart').toBeGreaterThan(10);
  });

  it('refuses a geometry without colours and a mode it does not know; readMesh exposes the colours', () => {
    const bare = tiltedQuad();
    bare.deleteAttribute('color');
    expect(() => renderReferenceFrame({ geometry: bare, model: 'phong', mode: 'colors', width: 9, height: 9 })).toThrow(
      /mode "colors" needs a "color" attribute/,
    );
    expect(() =>
      renderReferenceFrame({ geometry: tiltedQuad(), model: 'phong', mode: 'lines' as 'colors', width: 9, height: 9 }),
    ).toThrow(/mode must be 'triangles' or 'colors', got "lines"/);
    expect(Array.from(readMesh(tiltedQuad()).colors ?? [])).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1]);
    expect(readMesh(bare).colors).toBeNull();
  });
});
