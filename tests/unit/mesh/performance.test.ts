// Proves a 1M-triangle course JSON file loads (decode + JSON.parse + validation + geometry) in under 2× the time of JSON.parse alone; does NOT time browsers, workers or rendering.
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { loadMesh } from '../../../packages/shading-viewports/src/mesh/loadMesh';
import { parseCourseMesh } from '../../../packages/shading-viewports/src/mesh/parseCourseMesh';
import { textBytes, triangleCount } from './helpers';

describe('course JSON speed', () => {
  it('1M triangles: loadMesh < 2 × JSON.parse (best of 3 each, interleaved)', async () => {
    const torus = new THREE.TorusGeometry(1, 0.4, 500, 1000); // 500 × 1000 × 2 = 1,000,000 triangles
    const round = (a: ArrayLike<number>): number[] => Array.from(a, (v) => Math.round(v * 1e6) / 1e6);
    const mesh = {
      vertexPositions: round(torus.getAttribute('position').array),
      vertexNormals: round(torus.getAttribute('normal').array),
      vertexTextureCoords: round(torus.getAttribute('uv').array),
      indices: Array.from(torus.getIndex()!.array),
    };
    torus.dispose();
    const text = JSON.stringify(mesh);
    const bytes = textBytes(text);
    let bestJson = Infinity;
    let bestLoad = Infinity;
    for (let run = 0; run < 3; run++) {
      let t = performance.now();
      JSON.parse(text);
      bestJson = Math.min(bestJson, performance.now() - t);
      t = performance.now();
      const geometry = await loadMesh(bytes);
      bestLoad = Math.min(bestLoad, performance.now() - t);
      expect(triangleCount(geometry)).toBe(1_000_000);
      geometry.dispose();
    }
    // For information: the same mesh without normals (they are computed: weld, crease, split).
    const parsed = JSON.parse(text) as Record<string, unknown>;
    delete parsed.vertexNormals;
    const t = performance.now();
    parseCourseMesh(parsed);
    const computed = performance.now() - t;
    console.log(
      `mesh speed: ${(text.length / 1e6).toFixed(1)} MB, JSON.parse ${bestJson.toFixed(0)} ms, loadMesh ${bestLoad.toFixed(0)} ms ` +
        `(${(bestLoad / bestJson).toFixed(2)}×); without normals parseCourseMesh takes ${computed.toFixed(0)} ms`,
    );
    expect(bestLoad).toBeLessThan(2 * bestJson);
  }, 180_000);
});
