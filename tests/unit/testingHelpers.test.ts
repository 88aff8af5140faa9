// Proves the pure parts of shading-viewports/testing: the PNG decoder gives pngjs's pixels for every row filter and
// colour type Playwright and browsers write, referenceMask leaves out silhouettes, occlusion edges and (for flat
// shading) triangle edges and nothing else, and compareWithReference's statistics and limits. It does not drive a
// browser (fidelity.spec.ts, studentPrograms.spec.ts and the suite's reference specs grade with it there).
import { PNG } from 'pngjs';
import { BufferAttribute, BufferGeometry, SphereGeometry } from 'three';
import { describe, expect, it } from 'vitest';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference';
import { compareWithReference, decodePng, referenceMask } from '../../packages/shading-viewports/src/testing';

function randomImage(width: number, height: number, seed: number, opaque: boolean): Buffer {
  let state = seed;
  const next = () => ((state = (state * 1103515245 + 12345) & 0x7fffffff) >> 16) & 0xff;
  const data = Buffer.alloc(width * height * 4);
  for (let i = 0; i < data.length; i++) data[i] = i % 4 === 3 && opaque ? 255 : (next() + (i >> 6)) & 0xff;
  return data;
}

describe('decodePng', () => {
  for (const colorType of [2, 6] as const) {
    for (const filterType of [0, 1, 2, 3, 4, -1]) {
      it(`reads colour type ${colorType}, filter ${filterType} as pngjs does`, async () => {
        const png = new PNG({ width: 37, height: 23 });
        png.data = randomImage(37, 23, 7 + filterType, colorType === 2);
        const bytes = PNG.sync.write(png, { colorType, filterType });
        const decoded = await decodePng(bytes);
        const expected = PNG.sync.read(bytes);
        expect([decoded.width, decoded.height]).toEqual([37, 23]);
        expect(Buffer.from(decoded.data).equals(expected.data)).toBe(true);
      });
    }
  }
  it('refuses what is not a PNG, and 16-bit images, with a sentence', async () => {
    await expect(decodePng(new Uint8Array([1, 2, 3]))).rejects.toThrow('decodePng: not a PNG file');
    const png = new PNG({ width: 2, height: 2, bitDepth: 16 });
    png.data = Buffer.alloc(2 * 2 * 4, 200);
    await expect(decodePng(PNG.sync.write(png, { bitDepth: 16 }))).rejects.toThrow(/only 8-bit/);
  });
});

describe('compareWithReference', () => {
  const geometry = new SphereGeometry(1, 24, 13);
  const frame = renderReferenceFrame({ geometry, model: 'phong', width: 96, height: 96 });

  /** The reference, with some pixels made brighter: a stand-in for a GPU picture. */
  function disturbed(pixels: Uint8ClampedArray, every: number, by: number) {
    const data = Buffer.from(pixels);
    for (let p = 0; p < data.length / 4; p += every) data[4 * p] = Math.min(255, (data[4 * p] as number) + by);
    return { width: 96, height: 96, data };
  }

  it('passes the reference itself and fails a picture that is off, saying why', () => {
    const same = compareWithReference({ width: 96, height: 96, data: frame.pixels }, frame);
    expect(same).toMatchObject({ meanError: 0, offFraction: 0, worstError: 0, passed: true, failures: [] });
    const off = compareWithReference(disturbed(frame.pixels, 3, 40), frame);
    expect(off.passed).toBe(false);
    expect(off.failures.join('\n')).toMatch(/mean error [\d.]+ levels is above 1/);
    expect(off.failures.join('\n')).toMatch(/% of pixels are more than 2 levels off \(at most 0\.50 % allowed\)/);
  });
  it('takes a mask and limits of its own, or a plain picture as the reference', () => {
    const picture = disturbed(frame.pixels, 3, 40);
    const nothing = compareWithReference(picture, frame, { mask: new Uint8Array(96 * 96) });
    expect(nothing.compared).toBe(0);
    expect(nothing).toMatchObject({ judged: false, passed: false, failures: [] });
    expect(nothing.notJudged).toMatch(/only 0 of the 9216 pixels could be compared/);
    const lenient = compareWithReference(picture, frame, { maxMeanError: 100, maxOffFraction: 1 });
    expect(lenient.passed).toBe(true);
    const plain = compareWithReference(picture, { width: 96, height: 96, data: frame.pixels });
    expect(plain.compared).toBe(96 * 96);
  });
  it('refuses pictures and masks of the wrong size', () => {
    expect(() => compareWithReference({ width: 95, height: 96, data: new Uint8Array(95 * 96 * 4) }, frame)).toThrow(
      'compareWithReference: the picture is 95 x 96 but the reference is 96 x 96; render the reference at the canvas size',
    );
    expect(() =>
      compareWithReference({ width: 96, height: 96, data: frame.pixels }, frame, { mask: new Uint8Array(3) }),
    ).toThrow(/mask has 3 entries/);
  });
});

describe('referenceMask', () => {
  /** Quads (two triangles each, sharing a diagonal) facing the camera, as [x0, y0, x1, y1, z]; indexed, so a quad's two triangles share corners. */
  function quads(list: number[][]): BufferGeometry {
    const positions: number[] = [];
    const index: number[] = [];
    for (const [x0, y0, x1, y1, z] of list as [number, number, number, number, number][]) {
      const v = positions.length / 3;
      positions.push(x0, y0, z, x1, y0, z, x1, y1, z, x0, y1, z);
      index.push(v, v + 1, v + 2, v, v + 2, v + 3);
    }
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(new Float32Array(positions), 3));
    geometry.setAttribute(
      'normal',
      new BufferAttribute(
        new Float32Array(positions.length).map((_, i) => (i % 3 === 2 ? 1 : 0)),
        3,
      ),
    );
    geometry.setIndex(index);
    return geometry;
  }
  // A big quad and, nearer the camera, a small one over its middle that touches it nowhere: its outline is an occlusion edge.
  const frame = renderReferenceFrame({
    geometry: quads([
      [-1, -1, 1, 1, 0],
      [-0.3, -0.3, 0.3, 0.3, 0.5],
    ]),
    model: 'phong',
    width: 64,
    height: 64,
  });
  const at = (mask: Uint8Array, x: number, y: number) => mask[y * 64 + x];
  const mask = referenceMask(frame);
  // Where the small quad's border lies, from the frame itself: the first column of the row through the middle it covers.
  const row = 32;
  const border = Array.from({ length: 64 }, (_, x) => frame.triangle[row * 64 + x]!).findIndex((t) => t >= 2);
  it('keeps the inside of each surface, and leaves out the silhouette and the occlusion edge', () => {
    expect(border).toBeGreaterThan(10);
    expect(at(mask, border + 4, row), 'inside the near quad').toBe(1);
    expect(at(mask, border - 4, row), 'the far quad, beside the near one').toBe(1);
    expect(
      [border - 1, border].map((x) => at(mask, x, row)),
      'both sides of the occlusion edge',
    ).toEqual([0, 0]);
    const left = Array.from({ length: 64 }, (_, x) => frame.triangle[row * 64 + x]!).findIndex((t) => t >= 0);
    expect(
      [left - 1, left].map((x) => at(mask, x, row)),
      'the silhouette',
    ).toEqual([0, 0]);
  });
  it("keeps the edge between a quad's two triangles, which touch; with sameTriangle it leaves that out too", () => {
    // On the near quad's diagonal: a pixel whose neighbourhood holds both of its triangles.
    let diagonal = -1;
    for (let x = border + 2; x < 64 - border - 2 && diagonal < 0; x++) {
      const ids = new Set(
        [-1, 0, 1].flatMap((dy) => [-1, 0, 1].map((dx) => frame.triangle[(row + dy) * 64 + x + dx]!)),
      );
      if (ids.has(2) && ids.has(3)) diagonal = x;
    }
    expect(diagonal).toBeGreaterThan(0);
    expect(at(mask, diagonal, row)).toBe(1);
    expect(at(referenceMask(frame, { sameTriangle: true }), diagonal, row)).toBe(0);
  });
  it('without corners (a frame of an older kind, or a plain picture) leaves out silhouettes only', () => {
    const plain = referenceMask({ width: frame.width, height: frame.height, triangle: frame.triangle });
    expect([border - 1, border].map((x) => at(plain, x, row))).toEqual([1, 1]);
  });
});
