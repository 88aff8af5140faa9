// Proves the grading core's "not judged" rule (sceneVerdict, compareWithReference): a scene whose mask keeps fewer
// than minComparedFraction of the pixels (the torus at 300 × 300 in flat shading, a sphere drawn 24 × 24) is not
// judged, never "fail", whatever the picture, with the reason in a student's words; a scene with enough pixels is
// judged as before. The masks are counted here, apart from the code under test. It draws on the CPU reference only
// (the lab's and the CLI's use of the rule: tests/visual/labNotJudged.spec.ts, tests/cli/notJudged.test.ts).
import { SphereGeometry } from 'three';
import { describe, expect, it } from 'vitest';
import {
  DEFAULT_TOLERANCES,
  compareWithReference,
  referenceMask,
  sceneVerdict,
} from '../../../packages/shading-viewports/src/grading';
import { createPrimitive } from '../../../packages/shading-viewports/src/mesh/primitives/createPrimitive';
import { renderReferenceFrame } from '../../../packages/shading-viewports/src/reference';

const count = (mask: Uint8Array) => mask.reduce((sum, v) => sum + v, 0);
/** A picture far from `pixels`: every channel turned around. */
const wrong = (width: number, height: number, pixels: Uint8ClampedArray) => ({
  width,
  height,
  data: pixels.map((v, i) => (i % 4 === 3 ? v : 255 - v)),
});

describe('a scene with too few pixels to compare', () => {
  it('the torus at 300 × 300 in flat shading is not judged, right or wrong, and says why', async () => {
    const geometry = await createPrimitive('torus');
    const frame = renderReferenceFrame({ geometry, model: 'flat', width: 300, height: 300 });
    const kept = count(referenceMask(frame, { sameTriangle: true }));
    expect(kept).toBeLessThan(0.04 * 300 * 300);
    for (const picture of [{ width: 300, height: 300, data: frame.pixels }, wrong(300, 300, frame.pixels)]) {
      const verdict = sceneVerdict('flat', 'torus', picture, frame, DEFAULT_TOLERANCES);
      expect(verdict).toMatchObject({ judged: false, passed: true, failures: [], compared: kept });
      expect(verdict.notJudged).toBe(
        `not judged here: only ${kept} of the 90000 pixels could be compared with the reference (3600 are needed), because at 300 × 300 pixels this mesh's triangles are so small that almost every pixel touches an edge between two of them, where flat shading cannot be compared. This says nothing about your shader and costs no points; a larger picture of this scene would be judged.`,
      );
    }
  });
  it('a sphere drawn 24 × 24 is not judged in Phong shading either (the mesh covers too little)', () => {
    const frame = renderReferenceFrame({
      geometry: new SphereGeometry(1, 24, 13),
      model: 'phong',
      width: 24,
      height: 24,
    });
    const kept = count(referenceMask(frame));
    const verdict = sceneVerdict('phong', 'small', wrong(24, 24, frame.pixels), frame, {
      ...DEFAULT_TOLERANCES,
      minComparedFraction: 0.9,
    });
    expect(verdict).toMatchObject({ judged: false, passed: true, compared: kept });
    expect(verdict.notJudged).toContain('the mesh covers too little of the picture away from its outline');
  });
  it('compareWithReference alone gives the same reason but does not pass (a test that compares nothing proves nothing)', () => {
    const frame = renderReferenceFrame({
      geometry: new SphereGeometry(1, 24, 13),
      model: 'phong',
      width: 48,
      height: 48,
    });
    const none = compareWithReference({ width: 48, height: 48, data: frame.pixels }, frame, {
      mask: new Uint8Array(48 * 48),
    });
    expect(none).toMatchObject({ compared: 0, judged: false, passed: false, failures: [] });
    expect(none.notJudged).toMatch(/^not judged here: only 0 of the 2304 pixels could be compared/);
  });
});

describe('a scene with enough pixels', () => {
  it('the torus at 300 × 300 in Phong shading is judged: the reference passes, a wrong picture fails', async () => {
    const geometry = await createPrimitive('torus');
    const frame = renderReferenceFrame({ geometry, model: 'phong', width: 300, height: 300 });
    expect(count(referenceMask(frame))).toBeGreaterThanOrEqual(3600);
    const right = sceneVerdict(
      'phong',
      'torus',
      { width: 300, height: 300, data: frame.pixels },
      frame,
      DEFAULT_TOLERANCES,
    );
    expect(right).toMatchObject({ judged: true, notJudged: null, passed: true });
    const bad = sceneVerdict('phong', 'torus', wrong(300, 300, frame.pixels), frame, DEFAULT_TOLERANCES);
    expect(bad).toMatchObject({ judged: true, passed: false });
    expect(bad.failures[0]).toMatch(/^mean error [\d.]+ levels is above 1$/);
  });
});
