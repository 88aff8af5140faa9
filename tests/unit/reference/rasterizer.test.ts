// Proves the rasteriser's parts: the matrices equal three's (camera, scene graph, normal matrix), pixels on a shared
// edge are drawn exactly once (top-left rule), a scissor rectangle cuts nothing else, varyings are perspective-correct
// (and affine ones are not), and clipping keeps what is in front of the near plane. It does not look at lighting
// (renderReference.test.ts does).
import { Group, Matrix3, Mesh, PerspectiveCamera, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import {
  clipTriangle,
  rasterizeTriangle,
  referenceMatrices,
  renderReference,
  renderReferenceFrame,
  type ClipVertex,
} from '../../../packages/shading-viewports/src/reference';
import { CAMERA } from '../../../packages/shading-viewports/src/core/viewConstants';
import { countDifferent, trianglesGeometry } from './helpers';

const expectMatrixClose = (a: { elements: number[] }, b: { elements: number[] }) =>
  a.elements.forEach((e, i) => expect(e).toBeCloseTo(b.elements[i]!, 12));

describe('referenceMatrices', () => {
  const input = {
    center: [0.3, -1.2, 2] as const,
    radius: 2.5,
    scale: [1.6, 0.6, 1] as const,
    rotation: new Quaternion().setFromAxisAngle(new Vector3(1, 2, 0.5).normalize(), 0.7).toArray() as [
      number,
      number,
      number,
      number,
    ],
    zoom: 1.7,
    aspect: 4 / 3,
    normalMatrix: 'inverse-transpose' as const,
  };
  const m = referenceMatrices(input);

  it('projection equals THREE.PerspectiveCamera with the same fov, aspect, near, far and zoom', () => {
    const camera = new PerspectiveCamera(CAMERA.fov, input.aspect, CAMERA.near, CAMERA.far);
    camera.zoom = input.zoom;
    camera.updateProjectionMatrix();
    expectMatrixClose(m.projection, camera.projectionMatrix);
  });

  it('model-view equals the component scene graph: rotation group ⊃ scale group ⊃ normalised mesh, seen by the camera', () => {
    const camera = new PerspectiveCamera(CAMERA.fov, input.aspect, CAMERA.near, CAMERA.far);
    camera.position.set(0, 0, CAMERA.distance);
    camera.lookAt(0, 0, 0);
    camera.updateMatrixWorld(true);
    const rotation = new Group();
    rotation.quaternion.fromArray(input.rotation);
    const scale = new Group();
    scale.scale.fromArray(input.scale);
    const mesh = new Mesh();
    mesh.scale.setScalar(1 / input.radius);
    mesh.position.fromArray(input.center).multiplyScalar(-1 / input.radius);
    rotation.add(scale);
    scale.add(mesh);
    rotation.updateMatrixWorld(true);
    expectMatrixClose(m.model, mesh.matrixWorld);
    expectMatrixClose(m.view, camera.matrixWorldInverse);
    const modelView = camera.matrixWorldInverse.clone().multiply(mesh.matrixWorld);
    expectMatrixClose(m.modelView, modelView);
    expectMatrixClose(m.normalMatrix, new Matrix3().getNormalMatrix(modelView));
    // The naive one is the plain upper 3x3.
    expectMatrixClose(
      referenceMatrices({ ...input, normalMatrix: 'model-view' }).normalMatrix,
      new Matrix3().setFromMatrix4(modelView),
    );
  });
});

/** A clip-space vertex with w = 1 at pixel position (x, y) of a width x height image. */
function atPixel(x: number, y: number, width: number, height: number, varyings: number[] = []): ClipVertex {
  return { position: [(x / width) * 2 - 1, 1 - (y / height) * 2, 0, 1], varyings };
}

describe('rasterizeTriangle', () => {
  it('covers each pixel of a square split along its diagonal exactly once, even where centres lie on edges', () => {
    // Corners on pixel centres: the edges of both triangles, the diagonal included, run through rows of pixel
    // centres, so every tie the fill rule settles actually happens.
    const width = 20;
    const height = 20;
    const corners = [
      atPixel(2.5, 3.5, width, height),
      atPixel(15.5, 3.5, width, height),
      atPixel(15.5, 16.5, width, height),
      atPixel(2.5, 16.5, width, height),
    ];
    const hits = new Uint8Array(width * height);
    const count = (x: number, y: number) => hits[y * width + x]!++;
    for (const [a, b, c] of [
      [0, 1, 2],
      [0, 2, 3],
    ] as const)
      rasterizeTriangle(corners[a]!, corners[b]!, corners[c]!, width, height, 'perspective', count);
    // Of the 14 x 14 centres on or inside the square, the top-left rule keeps those on its top and left sides (13 x 13).
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const inside = x >= 2 && x < 15 && y >= 3 && y < 16;
        expect(hits[y * width + x], `(${x}, ${y})`).toBe(inside ? 1 : 0);
      }
    }
    // The same when the triangles are wound the other way.
    hits.fill(0);
    for (const [a, b, c] of [
      [0, 2, 1],
      [0, 3, 2],
    ] as const)
      rasterizeTriangle(corners[a]!, corners[b]!, corners[c]!, width, height, 'perspective', count);
    expect(hits.reduce((sum, h) => sum + h, 0)).toBe(13 * 13);
    expect(Math.max(...hits)).toBe(1);
  });

  it('a scissor rectangle keeps exactly the pixels inside it, with the same depth and varyings', () => {
    const width = 30;
    const height = 24;
    const a = atPixel(1.2, 2.7, width, height, [1, 0, 0]);
    const b = atPixel(28.4, 5.1, width, height, [0, 1, 0]);
    const c = atPixel(9.9, 22.6, width, height, [0, 0, 1]);
    const all = new Map<string, number[]>();
    rasterizeTriangle(
      a,
      b,
      c,
      width,
      height,
      'perspective',
      (x, y, depth, v) => all.set(`${x},${y}`, [depth, ...v]),
      4,
    );
    const scissor = { x: 7, y: 4, width: 9, height: 5 };
    const kept = new Map<string, number[]>();
    rasterizeTriangle(
      a,
      b,
      c,
      width,
      height,
      'perspective',
      (x, y, depth, v) => kept.set(`${x},${y}`, [depth, ...v]),
      4,
      scissor,
    );
    const expected = [...all].filter(([key]) => {
      const [x, y] = key.split(',').map(Number) as [number, number];
      return x >= 7 && x < 16 && y >= 4 && y < 9;
    });
    expect(expected.length).toBeGreaterThan(20);
    expect([...kept]).toEqual(expected);
  });

  it('a fan of thin triangles around a point leaves no gap and draws nothing twice', () => {
    const width = 41;
    const height = 41;
    const hits = new Uint8Array(width * height);
    const centre = atPixel(20.3, 19.7, width, height);
    const spokes = 37;
    for (let k = 0; k < spokes; k++) {
      const a = (2 * Math.PI * k) / spokes;
      const b = (2 * Math.PI * (k + 1)) / spokes;
      rasterizeTriangle(
        centre,
        atPixel(20.3 + 15 * Math.cos(a), 19.7 + 15 * Math.sin(a), width, height),
        atPixel(20.3 + 15 * Math.cos(b), 19.7 + 15 * Math.sin(b), width, height),
        width,
        height,
        'perspective',
        (x, y) => hits[y * width + x]!++,
      );
    }
    expect(Math.max(...hits)).toBe(1);
    // Every pixel well inside the polygon is covered.
    for (let y = 10; y <= 30; y++)
      for (let x = 10; x <= 30; x++)
        if (Math.hypot(x + 0.5 - 20.3, y + 0.5 - 19.7) < 13) expect(hits[y * width + x], `(${x}, ${y})`).toBe(1);
  });

  it('interpolates perspective-correctly: a varying equal to eye-space z is exact on a slanted quad; affine is not', () => {
    // Straight in eye space: a floor strip at y = −0.5 from z = −1.5 (near) to z = −6 (far), x from −1 to 1, projected
    // as the camera does (fov 45°, near 0.1, far 100). The varying at each corner is its eye-space z.
    const width = 64;
    const height = 64;
    const top = Math.tan(Math.PI / 8) * 0.1;
    const project = (x: number, y: number, z: number): ClipVertex => ({
      position: [
        (0.1 / top) * x,
        (0.1 / top) * y,
        (-(100 + 0.1) / (100 - 0.1)) * z - (2 * 100 * 0.1) / (100 - 0.1),
        -z,
      ],
      varyings: [z],
    });
    const corners = [project(-1, -0.5, -1.5), project(1, -0.5, -1.5), project(1, -0.5, -6), project(-1, -0.5, -6)];
    const check = (interpolation: 'perspective' | 'affine') => {
      let worst = 0;
      for (const [a, b, c] of [
        [0, 1, 2],
        [0, 2, 3],
      ] as const) {
        rasterizeTriangle(
          corners[a]!,
          corners[b]!,
          corners[c]!,
          width,
          height,
          interpolation,
          (x, y, _depth, varyings) => {
            // The ray through the pixel centre meets the plane y = −0.5 at z = −0.5 / ndcY · (1 / tan(fov / 2)).
            const ndcY = 1 - ((y + 0.5) / height) * 2;
            const trueZ = (0.5 / ndcY) * (0.1 / top);
            worst = Math.max(worst, Math.abs(varyings[0]! - trueZ));
            void x;
          },
        );
      }
      return worst;
    };
    expect(check('perspective')).toBeLessThan(1e-9);
    expect(check('affine')).toBeGreaterThan(0.3);
  });

  it('affine interpolation visibly changes a Phong picture of a slanted quad', () => {
    const quad = trianglesGeometry(
      [
        [-1, 0, -1, 1, 0, -1, 1, 0, 1],
        [-1, 0, -1, 1, 0, 1, -1, 0, 1],
      ],
      [0, 1, 0],
    );
    // Tilt the floor towards the camera by 60° about x, so its far edge is much farther than its near one.
    const rotation = new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), Math.PI / 3).toArray() as [
      number,
      number,
      number,
      number,
    ];
    const render = (interpolation: 'perspective' | 'affine') =>
      renderReference({
        geometry: quad,
        model: 'phong',
        material: 'chrome',
        light: { position: [0, 2, 1] },
        rotation,
        interpolation,
        width: 64,
        height: 64,
      });
    expect(countDifferent(render('perspective'), render('affine'), 2)).toBeGreaterThan(100);
  });
});

describe('clipTriangle', () => {
  const v = (x: number, y: number, z: number, w: number): ClipVertex => ({ position: [x, y, z, w], varyings: [z] });

  it('keeps a triangle inside the view volume as it is', () => {
    const t = [v(0, 0, 0, 1), v(1, 0, 0, 1), v(0, 1, 0, 1)] as const;
    expect(clipTriangle(...t)).toEqual([...t]);
  });

  it('cuts a corner behind the near plane into a quad on the plane, and drops a triangle wholly behind it', () => {
    const polygon = clipTriangle(v(0, 0, -2, 1), v(1, 0, 0, 1), v(0, 1, 0, 1));
    expect(polygon).toHaveLength(4);
    for (const p of polygon) expect(p.position[2] + p.position[3]).toBeGreaterThanOrEqual(-1e-12);
    // The new corners lie on the plane z = −w and carry the blended varying.
    expect(polygon.filter((p) => Math.abs(p.position[2] + p.position[3]) < 1e-12)).toHaveLength(2);
    expect(clipTriangle(v(0, 0, -2, 1), v(1, 0, -3, 1), v(0, 1, -2, 1))).toEqual([]);
  });

  it('a floor reaching behind the camera is cut at the near plane and drawn in front of it, without NaN', () => {
    // A triangle in the x-z plane stretched 10 times along z (to z ≈ ±8, past the eye at z = 3) and tilted by 10°
    // about x, so its plane passes half a unit from the eye instead of through it.
    const floor = trianglesGeometry([[-1, 0, -1, 1, 0, -1, 0, 0, 1]], [0, 1, 0]);
    const rotation = new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), Math.PI / 18).toArray() as [
      number,
      number,
      number,
      number,
    ];
    const frame = renderReferenceFrame({
      geometry: floor,
      model: 'phong',
      rotation,
      scale: [1, 1, 10],
      width: 32,
      height: 32,
    });
    expect(frame.depth.every((d) => d >= 0 && d <= 1)).toBe(true);
    const covered = frame.triangle.filter((t) => t >= 0).length;
    expect(covered).toBeGreaterThan(32 * 32 * 0.1);
    expect(covered).toBeLessThan(32 * 32);
  });
});
