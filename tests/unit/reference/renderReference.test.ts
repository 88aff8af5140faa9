// Proves the reference renderer draws what the course's equations say: pixels against phongLighting worked out by
// hand and against an independent ray caster, the depth test, no culling, the output format, symmetry, and the
// normal-matrix lesson. It does not prove the GPU agrees (tests/visual/reference.spec.ts compares the two).
import { BoxGeometry, IcosahedronGeometry, SphereGeometry, Vector3, Vector4 } from 'three';
import { describe, expect, it } from 'vitest';
import { phongLighting } from '../../../packages/shading-viewports/src/core/lightingEquation';
import { MATERIAL_PRESETS, type PhongMaterial } from '../../../packages/shading-viewports/src/core/materialPresets';
import {
  rasterizeTriangle,
  readMesh,
  referenceMatrices,
  renderReference,
  renderReferenceFrame,
  type ClipVertex,
} from '../../../packages/shading-viewports/src/reference';
import { expectedPixel } from '../../oracles/expectedPixel';
import { countDifferent, maxDifference, rgbAt, trianglesGeometry } from './helpers';

const MODELS = ['flat', 'gouraud', 'phong'] as const;
const white = [1, 1, 1] as const;
const toBytes = (rgb: readonly number[]) => rgb.map((c) => Math.round(c * 255));

describe('renderReference', () => {
  it('returns width*height RGBA bytes, opaque, the background where nothing is drawn', () => {
    const pixels = renderReference({
      geometry: new SphereGeometry(1, 16, 8),
      model: 'phong',
      width: 40,
      height: 30,
      background: '#102030',
    });
    expect(pixels).toBeInstanceOf(Uint8ClampedArray);
    expect(pixels.length).toBe(40 * 30 * 4);
    for (let i = 3; i < pixels.length; i += 4) expect(pixels[i]).toBe(255);
    expect(rgbAt(pixels, 40, 0, 0)).toEqual([0x10, 0x20, 0x30]);
    // The sphere fills the middle, in something other than the background.
    expect(rgbAt(pixels, 40, 20, 15)).not.toEqual([0x10, 0x20, 0x30]);
  });

  it('a quad facing the camera: the centre pixel is phongLighting at the origin, worked out by hand', () => {
    // A square of half-size 1 in the plane z = 0; its bounding sphere has radius √2, so it is shrunk by 1/√2 and stays
    // at the origin, which is (0, 0, −3) in eye space. The camera looks at it straight on; the light (3, 4, 5) is at
    // (3, 4, 2) in eye space. An odd image size puts the centre pixel's centre exactly on the view axis.
    const quad = trianglesGeometry([
      [-1, -1, 0, 1, -1, 0, 1, 1, 0],
      [-1, -1, 0, 1, 1, 0, -1, 1, 0],
    ]);
    const material = MATERIAL_PRESETS.gold;
    const expected = toBytes(phongLighting([0, 0, 1], [0, 0, -3], [3, 4, 2], material, white));
    for (const model of MODELS) {
      const pixels = renderReference({
        geometry: quad,
        model,
        material: 'gold',
        light: { position: [3, 4, 5], color: [1, 1, 1] },
        width: 65,
        height: 65,
      });
      // Gouraud blends vertex colours, so only flat and Phong hit the equation exactly at an interior point.
      if (model === 'gouraud') continue;
      expect(rgbAt(pixels, 65, 32, 32), model).toEqual(expected);
    }
  });

  it('the centre pixel of a fine sphere is phongLighting at its front pole, within one level', () => {
    // The front pole of the unit sphere is (0, 0, 1), i.e. (0, 0, −2) in eye space with normal +z.
    const material: PhongMaterial = {
      ambient: [0.05, 0.05, 0.1],
      diffuse: [0.2, 0.4, 0.8],
      specular: [0.9, 0.9, 0.9],
      shininess: 20,
    };
    const expected = toBytes(phongLighting([0, 0, 1], [0, 0, -2], [3, 4, 2], material, white));
    for (const model of MODELS) {
      const pixels = renderReference({
        geometry: new SphereGeometry(1, 256, 128),
        model,
        material,
        width: 33,
        height: 33,
      });
      rgbAt(pixels, 33, 16, 16).forEach((c, i) =>
        expect(Math.abs(c - expected[i]!), `${model} channel ${i}`).toBeLessThanOrEqual(1),
      );
    }
  });

  it('agrees with an independent ray caster (tests/visual/expectedPixel) over the whole sphere', () => {
    const geometry = new SphereGeometry(1, 48, 25, (2 * Math.PI) / 48 / 3);
    const width = 64;
    const height = 48;
    for (const model of MODELS) {
      const frame = renderReferenceFrame({
        geometry,
        model,
        material: 'bronze',
        light: { position: [-4, 1, 3], color: [1, 0.5, 0.25] },
        width,
        height,
      });
      let compared = 0;
      for (let y = 0; y < height; y += 3) {
        for (let x = 0; x < width; x += 3) {
          const ray = expectedPixel({
            geometry,
            model,
            light: [-4, 1, 3],
            lightColor: [1, 0.5, 0.25],
            material: MATERIAL_PRESETS.bronze,
            width,
            height,
            x,
            y,
          });
          const triangle = frame.triangle[y * width + x]!;
          // The ray caster and the rasteriser may disagree on a pixel whose centre lies on an edge; skip those.
          if (!ray || triangle < 0 || ray.face !== triangle) {
            expect(!!ray, `(${x}, ${y}) hit by one and not the other`).toBe(triangle >= 0);
            continue;
          }
          const got = rgbAt(frame.pixels, width, x, y);
          got.forEach((c, i) => expect(Math.abs(c - ray.rgb[i]!), `${model} (${x}, ${y})`).toBeLessThanOrEqual(1));
          compared++;
        }
      }
      expect(compared).toBeGreaterThan(50);
    }
  });

  it('depth test: the nearer of two overlapping triangles wins, whichever is drawn first', () => {
    // Two triangles over the centre, one at z = 0.5 (nearer the camera) and one at z = −0.5, told apart by their normals.
    const near = [-1, -1, 0.5, 1, -1, 0.5, 0, 1, 0.5];
    const far = [-1, -1, -0.5, 1, -1, -0.5, 0, 1, -0.5];
    for (const order of [
      [near, far],
      [far, near],
    ]) {
      const frame = renderReferenceFrame({ geometry: trianglesGeometry(order), model: 'flat', width: 31, height: 31 });
      const centre = 15 * 31 + 15;
      expect(frame.triangle[centre]).toBe(order.indexOf(near));
      expect(frame.depth[centre]).toBeLessThan(1);
    }
    // Same picture either way round: the draw order does not matter once depths differ.
    const a = renderReferenceFrame({ geometry: trianglesGeometry([near, far]), model: 'phong', width: 31, height: 31 });
    const b = renderReferenceFrame({ geometry: trianglesGeometry([far, near]), model: 'phong', width: 31, height: 31 });
    expect(a.pixels).toEqual(b.pixels);
    expect(a.depth).toEqual(b.depth);
  });

  it('draws both faces: a triangle wound either way gives the same picture (no culling), and its back faces the viewer in flat', () => {
    const ccw = trianglesGeometry([[-1, -1, 0, 1, -1, 0, 0, 1, 0]]);
    const cw = trianglesGeometry([[-1, -1, 0, 0, 1, 0, 1, -1, 0]]);
    for (const model of MODELS) {
      const a = renderReference({ geometry: ccw, model, width: 32, height: 32 });
      const b = renderReference({ geometry: cw, model, width: 32, height: 32 });
      expect(a, model).toEqual(b);
    }
  });

  it('an indexed geometry and its non-indexed copy give the same picture', () => {
    const box = new BoxGeometry(1, 1, 1);
    const rotation = [0.2, 0.3, 0.1, 0.9274] as const;
    for (const model of MODELS) {
      const a = renderReference({ geometry: box, model, rotation, width: 48, height: 48 });
      const b = renderReference({ geometry: box.toNonIndexed(), model, rotation, width: 48, height: 48 });
      expect(a, model).toEqual(b);
    }
  });

  it('is left-right symmetric for a symmetric scene (icosphere, light in the y-z plane)', () => {
    // The icosahedron and its subdivisions are symmetric under x → −x; so are the camera and a light at x = 0. An
    // even width puts no pixel centre on the mirror line.
    const geometry = new IcosahedronGeometry(1, 3);
    const width = 80;
    const height = 60;
    for (const model of MODELS) {
      const pixels = renderReference({
        geometry,
        model,
        material: 'silver',
        light: { position: [0, 3, 5] },
        width,
        height,
      });
      let asymmetric = 0;
      for (let y = 0; y < height; y++) {
        for (let x = 0; x < width / 2; x++) {
          const left = rgbAt(pixels, width, x, y);
          const right = rgbAt(pixels, width, width - 1 - x, y);
          if (left.some((c, i) => c !== right[i])) asymmetric++;
        }
      }
      expect(asymmetric, model).toBe(0);
    }
  });

  it("normalMatrix 'model-view' differs from 'inverse-transpose' under non-uniform scale, and not under uniform scale", () => {
    const geometry = new SphereGeometry(1, 48, 24);
    const render = (
      model: (typeof MODELS)[number],
      scale: [number, number, number],
      normalMatrix: 'inverse-transpose' | 'model-view',
    ) => renderReference({ geometry, model, scale, normalMatrix, material: 'jade', width: 64, height: 64 });
    for (const model of ['gouraud', 'phong'] as const) {
      const right = render(model, [2, 0.5, 1], 'inverse-transpose');
      const naive = render(model, [2, 0.5, 1], 'model-view');
      expect(countDifferent(right, naive, 2), model).toBeGreaterThan(200);
      // A uniform scale changes only the normals' length, which is normalised away.
      expect(
        maxDifference(
          render(model, [1.4, 1.4, 1.4], 'inverse-transpose'),
          render(model, [1.4, 1.4, 1.4], 'model-view'),
        ),
        model,
      ).toBeLessThanOrEqual(1);
    }
    // Flat shading takes the normal from the triangle's plane, not from a normal matrix.
    expect(render('flat', [2, 0.5, 1], 'model-view')).toEqual(render('flat', [2, 0.5, 1], 'inverse-transpose'));
  });

  it('zoom 1 shows the mesh twice as large as zoom 0.5', () => {
    const geometry = new SphereGeometry(1, 32, 16);
    const covered = (zoom: number) =>
      renderReferenceFrame({ geometry, model: 'flat', zoom, width: 100, height: 100 }).triangle.filter((t) => t >= 0)
        .length;
    // Four times the area, give or take the pixels along the outline.
    const ratio = covered(1) / covered(0.5);
    expect(ratio).toBeGreaterThan(3.8);
    expect(ratio).toBeLessThan(4.2);
  });

  it('accepts preset names and CSS colours, and refuses a size it cannot draw', () => {
    const geometry = new SphereGeometry(1, 16, 8);
    expect(
      renderReference({
        geometry,
        model: 'phong',
        material: 'ruby',
        light: { position: [3, 4, 5], color: '#ff8040' },
        width: 8,
        height: 8,
      }),
    ).toEqual(
      renderReference({
        geometry,
        model: 'phong',
        material: MATERIAL_PRESETS.ruby,
        light: { position: [3, 4, 5], color: [1, 128 / 255, 64 / 255] },
        width: 8,
        height: 8,
      }),
    );
    expect(() => renderReference({ geometry, model: 'phong', width: 0, height: 8 })).toThrow(/width and height/);
  });
});

describe('flat shading normal', () => {
  it("equals normalize(cross(dFdx(posEye), dFdy(posEye))), the GPU's, for either winding of a tilted triangle", () => {
    // Differences of the interpolated eye position to the right neighbour (dFdx) and to the pixel above (dFdy: GL's
    // window y points up), taken from the rasteriser itself, give the normal the flat fragment shader computes.
    const width = 64;
    const height = 64;
    for (const corners of [
      [-1, -0.8, 0.6, 1, -0.6, -0.4, -0.2, 1, 0.1],
      [-1, -0.8, 0.6, -0.2, 1, 0.1, 1, -0.6, -0.4],
    ]) {
      const geometry = trianglesGeometry([corners]);
      const mesh = readMesh(geometry);
      const m = referenceMatrices({
        center: mesh.center,
        radius: mesh.radius,
        scale: [1, 1, 1],
        rotation: [0, 0, 0, 1],
        zoom: 1,
        aspect: 1,
        normalMatrix: 'inverse-transpose',
      });
      const clip = [0, 1, 2].map((k): ClipVertex => {
        const eye = new Vector3(corners[3 * k]!, corners[3 * k + 1]!, corners[3 * k + 2]!).applyMatrix4(m.modelView);
        const c = new Vector4(eye.x, eye.y, eye.z, 1).applyMatrix4(m.projection);
        return { position: [c.x, c.y, c.z, c.w], varyings: [eye.x, eye.y, eye.z] };
      });
      const eyeAt = new Map<number, Vector3>();
      rasterizeTriangle(clip[0]!, clip[1]!, clip[2]!, width, height, 'perspective', (x, y, _d, v) =>
        eyeAt.set(y * width + x, new Vector3(v[0], v[1], v[2])),
      );
      const [x, y] = [32, 32];
      const here = eyeAt.get(y * width + x)!;
      const dFdx = eyeAt
        .get(y * width + x + 1)!
        .clone()
        .sub(here);
      const dFdy = eyeAt
        .get((y - 1) * width + x)!
        .clone()
        .sub(here);
      const normal = new Vector3().crossVectors(dFdx, dFdy).normalize();
      // It faces the camera, which sits at the eye-space origin.
      expect(normal.dot(here)).toBeLessThan(0);
      const frame = renderReferenceFrame({ geometry, model: 'flat', material: 'pearl', width, height });
      const expected = toBytes(
        phongLighting(
          [normal.x, normal.y, normal.z],
          [here.x, here.y, here.z],
          [3, 4, 2],
          MATERIAL_PRESETS.pearl,
          white,
        ),
      );
      expect(rgbAt(frame.pixels, width, x, y)).toEqual(expected);
    }
  });
});
