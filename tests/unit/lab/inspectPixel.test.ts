// Proves the lab's pixel inspector reports what the reference renderer computed at a pixel: the triangle's corners,
// the barycentric weights (area ratios and perspective-correct), N·L, R·V or N·H and the three terms, against an
// oracle written here from the slides' definitions with three's math (an Object3D hierarchy, a PerspectiveCamera),
// at seeded random pixels of random scenes of the sphere and the course teapot; the colour against the frame's pixel;
// null over the background; a clipped triangle against the ray's 3D barycentrics; the time per call. It does not prove
// the reference equals the GPU (tests/visual does).
import { BufferAttribute, BufferGeometry, Plane, SphereGeometry, Triangle, Vector3, Vector4 } from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import type { Rgb } from '../../../packages/shading-viewports/src/core/materialPresets';
import { blendCorners } from '../../../packages/shading-viewports/src/lab/inspect/blendCorners';
import { inspectPixel } from '../../../packages/shading-viewports/src/lab/inspect/inspectPixel';
import { loadMesh } from '../../../packages/shading-viewports/src/mesh/loadMesh';
import { renderReferenceFrame, type ReferenceOptions } from '../../../packages/shading-viewports/src/reference';
import { seededRandom } from '../../oracles/seededRandom';
import { oracleCamera, pixelOracle, v3, type Scene } from '../../oracles/pixelOracle';

const MODELS = ['flat', 'gouraud', 'phong', 'blinn-phong'] as const;

// ---- The scenes: seeded, odd and non-square sizes, random lights, materials, rotations, zoom, scale. ----

function randomScene(random: () => number): Scene {
  const odd = (lo: number, hi: number) => 2 * Math.floor((lo + random() * (hi - lo)) / 2) + 1;
  const rgb = (lo: number, hi: number): Rgb => [
    lo + random() * (hi - lo),
    lo + random() * (hi - lo),
    lo + random() * (hi - lo),
  ];
  const q = new Vector4(random() - 0.5, random() - 0.5, random() - 0.5, random() - 0.5).normalize();
  const width = odd(121, 261);
  return {
    width,
    height: width + 2 * Math.floor(8 + random() * 30) * (random() < 0.5 ? -1 : 1),
    light: [(random() - 0.5) * 12, (random() - 0.5) * 12, 1 + random() * 8],
    lightColor: rgb(0.4, 1),
    material: { ambient: rgb(0, 0.25), diffuse: rgb(0.1, 0.9), specular: rgb(0.1, 1), shininess: 1 + random() * 120 },
    rotation: [q.x, q.y, q.z, q.w],
    zoom: 0.7 + random() * 1.3,
    scale: random() < 0.5 ? [1, 1, 1] : [0.6 + random() * 0.8, 0.6 + random() * 0.8, 0.6 + random() * 0.8],
    subpixelBits: [0, 4, 8][Math.floor(random() * 3)]!,
    interpolation: random() < 0.8 ? 'perspective' : 'affine',
  };
}

function optionsOf(geometry: BufferGeometry, model: (typeof MODELS)[number], s: Scene): ReferenceOptions {
  return {
    geometry,
    model,
    width: s.width,
    height: s.height,
    light: { position: s.light, color: s.lightColor },
    material: s.material,
    rotation: s.rotation,
    zoom: s.zoom,
    scale: s.scale,
    subpixelBits: s.subpixelBits,
    interpolation: s.interpolation,
  };
}

const closeAll = (got: readonly number[], want: readonly number[], tolerance: number, what: string) => {
  expect(got.length, what).toBe(want.length);
  got.forEach((g, i) =>
    expect(Math.abs(g - want[i]!), `${what}[${i}]: ${g} vs ${want[i]}`).toBeLessThanOrEqual(tolerance),
  );
};

let teapot: BufferGeometry;
beforeAll(async () => {
  teapot = await loadMesh('teapot');
});

describe('inspectPixel', () => {
  it.each([
    ['sphere', 0x5eed01],
    ['teapot', 0x7ea907],
  ] as const)(
    'equals the slides’ computation at seeded random pixels of random %s scenes, every model',
    (meshName, seed) => {
      const random = seededRandom(seed);
      const geometry = meshName === 'sphere' ? new SphereGeometry(1, 24, 12) : teapot;
      const index = geometry.getIndex();
      let inspected = 0;
      for (let scene = 0; scene < 3; scene++) {
        for (const model of MODELS) {
          const s = randomScene(random);
          const options = optionsOf(geometry, model, s);
          const frame = renderReferenceFrame(options);
          const covered: number[] = [];
          const background: number[] = [];
          frame.triangle.forEach((t, i) => (t >= 0 ? covered : background).push(i));
          expect(covered.length, 'the mesh is in view').toBeGreaterThan(100);
          for (let n = 0; n < 12; n++) {
            const pixel = covered[Math.floor(random() * covered.length)]!;
            const x = pixel % s.width;
            const y = Math.floor(pixel / s.width);
            const where = `${meshName} ${model} scene ${scene} (${x}, ${y}) ${s.width}x${s.height} bits ${s.subpixelBits} ${s.interpolation}`;
            const got = inspectPixel(options, frame, x, y)!;
            expect(got, where).not.toBeNull();
            expect(got.model).toBe(model);
            expect(got.triangle, where).toBe(frame.triangle[pixel]);
            // Neither mesh has degenerate triangles, so the numbers are the geometry's own.
            const t = got.triangle;
            const corners = index
              ? [index.getX(3 * t), index.getX(3 * t + 1), index.getX(3 * t + 2)]
              : [3 * t, 3 * t + 1, 3 * t + 2];
            expect([...got.vertexIndices], where).toEqual(corners);
            expect([...got.rgb]).toEqual([...frame.pixels.slice(4 * pixel, 4 * pixel + 3)]);

            const o = pixelOracle(geometry, s, model, corners, x, y);
            // The pixel centre lies in the triangle the reference says won it.
            for (const w of o.areaRatios) expect(w, where).toBeGreaterThanOrEqual(-1e-9);
            expect(got.clipped).toBe(false);
            closeAll(got.weights.areaRatios!, o.areaRatios, 1e-6, `${where} area ratios`);
            closeAll(got.weights.perspective, o.perspective, 1e-6, `${where} perspective weights`);
            closeAll(got.weights.affine, o.areaRatios, 1e-6, `${where} affine weights`);
            expect(got.weights.used).toBe(s.interpolation);
            got.vertices.forEach((v, k) =>
              closeAll([v.window!.x, v.window!.y], [o.win[k]!.x, o.win[k]!.y], 1e-6, `${where} window of corner ${k}`),
            );
            closeAll(got.lightEye, o.lightEye, 1e-9, `${where} light in eye space`);

            if (model === 'gouraud') {
              expect(got.lighting).toBeNull();
              got.vertices.forEach((v, k) => closeAll(v.lighting!.color, o.vertexColors![k]!, 1e-5, `${where} c${k}`));
              closeAll(got.blendedVertexColor!, o.color, 1e-5, `${where} blended colour`);
              // The blend of the corners' colours is what the rasteriser handed the fragment stage.
              closeAll(got.blendedVertexColor!, got.color, 1e-12, `${where} blend = varyings`);
            } else {
              const l = got.lighting!;
              expect(l.NdotL, `${where} N·L`).toBeCloseTo(o.terms!.NdotL, 5);
              expect(model === 'blinn-phong' ? l.NdotH! : l.RdotV!, `${where} R·V or N·H`).toBeCloseTo(
                o.terms!.highlightBase,
                5,
              );
              expect(model === 'blinn-phong' ? l.RdotV : l.NdotH).toBeNull();
              closeAll(l.ambient, o.terms!.ambient, 1e-5, `${where} ambient`);
              closeAll(l.diffuse, o.terms!.diffuse, 1e-5, `${where} diffuse`);
              closeAll(l.specular, o.terms!.specular, 1e-5, `${where} specular`);
              closeAll(l.color, o.color, 1e-5, `${where} colour`);
              // The lighting shown is the fragment stage's own computation, to the bit.
              expect([...l.color]).toEqual([...got.color]);
              expect(got.blendedVertexColor).toBeNull();
            }
            // The colour reported is the pixel's before rounding; the oracle's is within one level of it.
            expect(
              got.color.map((c) => Math.round(c * 255)),
              where,
            ).toEqual([...got.rgb]);
            o.color.forEach((c, i) =>
              expect(Math.abs(Math.round(c * 255) - got.rgb[i]!), `${where} oracle vs pixel`).toBeLessThanOrEqual(1),
            );
            inspected++;
          }
          // Over the background (and outside the frame) there is nothing to inspect.
          for (let n = 0; n < 3 && background.length > 0; n++) {
            const pixel = background[Math.floor(random() * background.length)]!;
            expect(inspectPixel(options, frame, pixel % s.width, Math.floor(pixel / s.width))).toBeNull();
          }
          expect(inspectPixel(options, frame, s.width, 0)).toBeNull();
          expect(inspectPixel(options, frame, 0, -1)).toBeNull();
        }
      }
      expect(inspected).toBe(3 * MODELS.length * 12);
    },
  );

  it('a triangle cut by the near plane: the perspective weights are the barycentric coordinates of the ray’s hit', () => {
    // A long triangle along the view axis, tilted by 23° about x and stretched in z (scale) so that one corner passes
    // behind the camera (the camera is at z = 3, the near plane 0.1 in front of it). subpixelBits 0: positions exact, as the ray is.
    const geometry = new BufferGeometry();
    geometry.setAttribute(
      'position',
      new BufferAttribute(new Float32Array([-1, -0.4, -1, 1, -0.4, -1, 0, -0.4, 1]), 3),
    );
    geometry.setAttribute('normal', new BufferAttribute(new Float32Array([0, 1, 0, 0, 1, 0, 0, 1, 0]), 3));
    const s: Scene = {
      ...randomScene(seededRandom(3)),
      width: 151,
      height: 99,
      rotation: [Math.sin(0.2), 0, 0, Math.cos(0.2)],
      scale: [1, 1, 6],
      zoom: 1,
      subpixelBits: 0,
      interpolation: 'perspective',
    };
    const options = optionsOf(geometry, 'phong', s);
    const frame = renderReferenceFrame(options);
    const { camera, modelView } = oracleCamera(geometry, s);
    const position = geometry.getAttribute('position');
    const eye = [0, 1, 2].map((i) => new Vector3().fromBufferAttribute(position, i).applyMatrix4(modelView));
    expect(eye[2]!.z, 'the third corner is behind the camera').toBeGreaterThan(0);
    const triangle = new Triangle(eye[0], eye[1], eye[2]);
    const plane = triangle.getPlane(new Plane());
    let checked = 0;
    for (let y = 0; y < s.height; y += 7) {
      for (let x = 0; x < s.width; x += 7) {
        const got = inspectPixel(options, frame, x, y);
        if (!got) continue;
        expect(got.clipped).toBe(true);
        expect(got.weights.areaRatios).toBeNull();
        expect(got.vertices[2].window).toBeNull();
        // The ray through the pixel centre, in eye space: from the origin through the point on the near plane.
        const ndc = new Vector3(((x + 0.5) / s.width) * 2 - 1, 1 - ((y + 0.5) / s.height) * 2, -1).applyMatrix4(
          camera.projectionMatrixInverse,
        );
        const t = -plane.constant / plane.normal.dot(ndc);
        const hit = ndc.clone().multiplyScalar(t);
        const bary = triangle.getBarycoord(hit, new Vector3())!;
        closeAll(got.weights.perspective, [bary.x, bary.y, bary.z], 1e-6, `(${x}, ${y})`);
        closeAll(got.pointEye, v3(hit), 1e-6, `(${x}, ${y}) point`);
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(20);
  });

  it('blendCorners blends any per-vertex value with the weights, component by component', () => {
    expect(
      blendCorners(
        [0.5, 0.25, 0.25],
        [
          [1, 0, 4, 8],
          [0, 1, 0, 0],
          [0, 0, 1, 4],
        ],
      ),
    ).toEqual([0.5, 0.25, 2.25, 5]);
  });

  it('refuses pixels that are not whole numbers, and a frame that is not the options’ picture', () => {
    const options = optionsOf(new SphereGeometry(1, 16, 8), 'phong', {
      ...randomScene(seededRandom(9)),
      width: 41,
      height: 31,
      zoom: 1,
    });
    const frame = renderReferenceFrame(options);
    expect(() => inspectPixel(options, frame, 10.5, 3)).toThrow(/whole pixel/);
    expect(() => inspectPixel({ ...options, width: 43 }, frame, 20, 15)).toThrow(/41 x 31/);
    expect(() => inspectPixel({ ...options, rotation: [0, 1, 0, 0] }, frame, 20, 15)).toThrow(
      /not drawn from these options/,
    );
  });

  it('takes well under 5 ms a call for the teapot (measured after the frame’s first call)', () => {
    const s = randomScene(seededRandom(42));
    const options = optionsOf(teapot, 'phong', { ...s, width: 401, height: 399, zoom: 1 });
    const frame = renderReferenceFrame(options);
    const covered = [...frame.triangle.keys()].filter((i) => frame.triangle[i]! >= 0);
    const first = performance.now();
    inspectPixel(options, frame, covered[0]! % 401, Math.floor(covered[0]! / 401));
    const prepare = performance.now() - first;
    const calls = 2000;
    const start = performance.now();
    for (let n = 0; n < calls; n++) {
      const pixel = covered[(n * 7919) % covered.length]!;
      inspectPixel(options, frame, pixel % 401, Math.floor(pixel / 401));
    }
    const perCall = (performance.now() - start) / calls;
    console.log(
      `inspectPixel, teapot 401 x 399, phong: first call ${prepare.toFixed(1)} ms (prepares the scene), then ${(perCall * 1000).toFixed(1)} µs a call`,
    );
    expect(perCall).toBeLessThan(1);
  });
});
