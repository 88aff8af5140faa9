// Proves the pure parts of shading-viewports/testing: the PNG decoder gives pngjs's pixels for every row filter and
// colour type Playwright and browsers write, and compareWithReference gives the very figures of reference.spec.ts's
// own comparison (same mask, same statistics). It does not drive a browser (fidelity.spec.ts does).
import { PNG } from 'pngjs';
import { SphereGeometry } from 'three';
import { describe, expect, it } from 'vitest';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference';
import { compareWithReference, decodePng, referenceMask } from '../../packages/shading-viewports/src/testing';
import { compareImages, comparisonMask } from '../visual/referenceScenes';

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
  const flat = renderReferenceFrame({ geometry, model: 'flat', width: 96, height: 96 });

  /** The reference, with some pixels made brighter: a stand-in for a GPU picture. */
  function disturbed(pixels: Uint8ClampedArray, every: number, by: number) {
    const data = Buffer.from(pixels);
    for (let p = 0; p < data.length / 4; p += every) data[4 * p] = Math.min(255, (data[4 * p] as number) + by);
    return { width: 96, height: 96, data };
  }

  it('uses the mask and the statistics of reference.spec.ts', () => {
    for (const [reference, sameTriangle] of [[frame, false], [flat, true]] as const) {
      expect(Array.from(referenceMask(reference, { sameTriangle }))).toEqual(Array.from(comparisonMask(reference, sameTriangle)));
      const picture = disturbed(reference.pixels, 7, 5);
      const ours = compareWithReference(picture, reference, { sameTriangle });
      const theirs = compareImages(picture, reference.pixels, comparisonMask(reference, sameTriangle));
      expect(ours).toMatchObject({ compared: theirs.compared, meanError: theirs.meanError, offFraction: theirs.fractionOff, worstError: theirs.worstError });
    }
  });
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
    expect(nothing.failures[0]).toMatch(/only 0 pixels were compared/);
    const lenient = compareWithReference(picture, frame, { maxMeanError: 100, maxOffFraction: 1 });
    expect(lenient.passed).toBe(true);
    const plain = compareWithReference(picture, { width: 96, height: 96, data: frame.pixels });
    expect(plain.compared).toBe(96 * 96);
  });
  it('refuses pictures and masks of the wrong size', () => {
    expect(() => compareWithReference({ width: 95, height: 96, data: new Uint8Array(95 * 96 * 4) }, frame)).toThrow(
      'compareWithReference: the picture is 95 x 96 but the reference is 96 x 96; render the reference at the canvas size',
    );
    expect(() => compareWithReference({ width: 96, height: 96, data: frame.pixels }, frame, { mask: new Uint8Array(3) })).toThrow(/mask has 3 entries/);
  });
});
