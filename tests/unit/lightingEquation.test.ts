// Proves the TypeScript lighting equation (used by the visual tests to compute expected pixels) against values worked
// out by hand from the course's formula. It does not run the GLSL (the Playwright suite compares pixels to this).
import { describe, expect, it } from 'vitest';
import { phongLighting } from '../../packages/shading-viewports/src/core/lightingEquation';
import type { PhongMaterial } from '../../packages/shading-viewports/src/core/materialPresets';

const white = [1, 1, 1] as const;
const material: PhongMaterial = {
  ambient: [0.1, 0.2, 0.3],
  diffuse: [0.5, 0.4, 0.3],
  specular: [0.2, 0.3, 0.4],
  shininess: 10,
};

describe('phongLighting', () => {
  it('light and viewer straight along the normal: ka + kd + ks', () => {
    // N = V = L = +z, so N·L = 1 and R = N, R·V = 1.
    const c = phongLighting([0, 0, 1], [0, 0, -2], [0, 0, 5], material, white);
    expect(c[0]).toBeCloseTo(0.1 + 0.5 + 0.2, 12);
    expect(c[1]).toBeCloseTo(0.2 + 0.4 + 0.3, 12);
    expect(c[2]).toBeCloseTo(1, 12); // 0.3 + 0.3 + 0.4 = 1.0
  });

  it('light at 60° from the normal, viewer on the normal: diffuse cos 60°, specular (cos 120°→0)... worked by hand', () => {
    // Point at origin-ish: positionEye = (0,0,-2), N = +z; light direction L = (sin60, 0, cos60).
    const L = [Math.sin(Math.PI / 3), 0, Math.cos(Math.PI / 3)] as const;
    const lightEye = [L[0] * 100, L[1] * 100, -2 + L[2] * 100] as const;
    // R = 2(N·L)N − L = (−sin60, 0, cos60); V = +z; R·V = cos60 = 0.5.
    const expected = (i: 0 | 1 | 2) =>
      material.ambient[i] + material.diffuse[i] * 0.5 + material.specular[i] * Math.pow(0.5, 10);
    const c = phongLighting([0, 0, 1], [0, 0, -2], lightEye, material, white);
    [0, 1, 2].forEach((i) => expect(c[i as 0]).toBeCloseTo(expected(i as 0), 9));
  });

  it('light behind the surface: ambient only, no highlight even though R·V > 0', () => {
    const c = phongLighting([0, 0, 1], [0, 0, -2], [0, 0, -10], material, white);
    expect(c).toEqual([0.1, 0.2, 0.3]);
  });

  it('multiplies diffuse and specular, not ambient, by the light colour', () => {
    const c = phongLighting([0, 0, 1], [0, 0, -2], [0, 0, 5], material, [0.5, 0, 1]);
    expect(c[0]).toBeCloseTo(0.1 + 0.5 * 0.5 + 0.5 * 0.2, 12);
    expect(c[1]).toBeCloseTo(0.2, 12);
  });

  it('clamps to [0, 1]', () => {
    const bright: PhongMaterial = {
      ambient: [0.9, 0.9, 0.9],
      diffuse: [0.9, 0.9, 0.9],
      specular: [0.9, 0.9, 0.9],
      shininess: 1,
    };
    expect(phongLighting([0, 0, 1], [0, 0, -2], [0, 0, 5], bright, white)).toEqual([1, 1, 1]);
  });
});
