// The slides' computation of one pixel, step by step, with three's objects and nothing of the package but the
// options' meaning: the scene graph and camera of the contract, window positions on the rasteriser's sub-pixel grid,
// area-ratio and perspective-correct barycentric weights, and the Phong (or Blinn-Phong) equation with the shaders'
// N·L > 0 guard. The oracle of the lab's inspector (tests/unit/lab/inspectPixel.test.ts, tests/visual/labInspector.spec.ts).
import {
  Group,
  Matrix3,
  Object3D,
  PerspectiveCamera,
  Vector3,
  Vector4,
  type BufferGeometry,
  type Matrix4,
} from 'three';
import type { PhongMaterial, Rgb } from '../../packages/shading-viewports/src/core/materialPresets';

export type V3 = [number, number, number];

export const v3 = (v: Vector3): V3 => [v.x, v.y, v.z];
const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const unit = (a: V3): V3 => v3(new Vector3(...a).normalize());
const blend = (w: readonly number[], values: V3[]): V3 =>
  [0, 1, 2].map((i) => w[0]! * values[0]![i]! + w[1]! * values[1]![i]! + w[2]! * values[2]![i]!) as V3;
/** GLSL's reflect(I, N) = I − 2 (N·I) N. */
const reflect = (I: V3, N: V3): V3 => I.map((x, i) => x - 2 * dot(N, I) * N[i]!) as V3;

export interface OracleTerms {
  NdotL: number;
  highlightBase: number;
  ambient: V3;
  diffuse: V3;
  specular: V3;
  color: V3;
}

/** Phong (R = normalize(−reflect(L, N)), R·V) or Blinn-Phong (H = normalize(L + V), N·H), the N·L > 0 guard of the shaders. */
export function lightingOracle(N: V3, P: V3, lightEye: V3, m: PhongMaterial, lc: Rgb, blinn: boolean): OracleTerms {
  const L = unit([lightEye[0] - P[0], lightEye[1] - P[1], lightEye[2] - P[2]]);
  const V = unit([-P[0], -P[1], -P[2]]);
  const NdotL = dot(N, L);
  const highlightBase = blinn
    ? dot(N, unit([L[0] + V[0], L[1] + V[1], L[2] + V[2]]))
    : dot(unit(reflect(L, N).map((x) => -x) as V3), V);
  const highlight = NdotL > 0 ? Math.pow(Math.max(highlightBase, 0), m.shininess) : 0;
  const ambient = [...m.ambient] as V3;
  const diffuse = [0, 1, 2].map((i) => lc[i]! * m.diffuse[i]! * Math.max(NdotL, 0)) as V3;
  const specular = [0, 1, 2].map((i) => lc[i]! * m.specular[i]! * highlight) as V3;
  const color = [0, 1, 2].map((i) => Math.min(1, Math.max(0, ambient[i]! + diffuse[i]! + specular[i]!))) as V3;
  return { NdotL, highlightBase, ambient, diffuse, specular, color };
}

export interface Scene {
  width: number;
  height: number;
  light: V3;
  lightColor: Rgb;
  material: PhongMaterial;
  rotation: [number, number, number, number];
  zoom: number;
  scale: V3;
  subpixelBits: number;
  interpolation: 'perspective' | 'affine';
}

/** The component's scene graph and camera as the contract describes them, built with three's objects. */
export function oracleCamera(geometry: BufferGeometry, s: Scene) {
  geometry.computeBoundingSphere();
  const sphere = geometry.boundingSphere!;
  const mesh = new Object3D();
  mesh.scale.setScalar(1 / sphere.radius);
  mesh.position.copy(sphere.center).multiplyScalar(-1 / sphere.radius);
  const scaling = new Group();
  scaling.scale.set(...s.scale);
  const rotating = new Group();
  rotating.quaternion.set(...s.rotation).normalize();
  rotating.add(scaling);
  scaling.add(mesh);
  rotating.updateMatrixWorld(true);
  const camera = new PerspectiveCamera(45, s.width / s.height, 0.1, 100);
  camera.zoom = s.zoom;
  camera.position.set(0, 0, 3);
  camera.lookAt(0, 0, 0);
  camera.updateProjectionMatrix();
  camera.updateMatrixWorld(true);
  const modelView: Matrix4 = camera.matrixWorldInverse.clone().multiply(mesh.matrixWorld);
  return {
    camera,
    modelView,
    normalMatrix: new Matrix3().getNormalMatrix(modelView),
    lightEye: v3(new Vector3(...s.light).applyMatrix4(camera.matrixWorldInverse)),
  };
}

/** Everything the slides compute for pixel (x, y) of triangle (a, b, c). */
export function pixelOracle(
  geometry: BufferGeometry,
  s: Scene,
  model: 'flat' | 'gouraud' | 'phong' | 'blinn-phong',
  corners: readonly number[],
  x: number,
  y: number,
) {
  const { camera, modelView, normalMatrix, lightEye } = oracleCamera(geometry, s);
  const position = geometry.getAttribute('position');
  const normal = geometry.getAttribute('normal');
  const eye = corners.map((i) => v3(new Vector3().fromBufferAttribute(position, i).applyMatrix4(modelView)));
  const normalEye = corners.map((i) => v3(new Vector3().fromBufferAttribute(normal, i).applyMatrix3(normalMatrix)));
  const steps = 2 ** s.subpixelBits;
  // Positions on the rasteriser's sub-pixel grid (0 bits: exact).
  const snap = (p: number) => (s.subpixelBits > 0 ? Math.round(p * steps) / steps : p);
  // Clip space, the divide by w, and the viewport: x to the right, y down, in pixels.
  const windowOf = (p: V3) => {
    const clip = new Vector4(p[0], p[1], p[2], 1).applyMatrix4(camera.projectionMatrix);
    return {
      x: snap(((clip.x / clip.w + 1) / 2) * s.width),
      y: snap(((1 - clip.y / clip.w) / 2) * s.height),
      w: clip.w,
    };
  };
  const win = eye.map(windowOf);
  const area = (p: { x: number; y: number }, q: { x: number; y: number }, r: { x: number; y: number }) =>
    ((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x)) / 2;
  const P = { x: x + 0.5, y: y + 0.5 };
  const [A, B, C] = win as [(typeof win)[0], (typeof win)[0], (typeof win)[0]];
  const whole = area(A, B, C);
  const areaRatios = [area(P, B, C) / whole, area(A, P, C) / whole, area(A, B, P) / whole];
  const q = areaRatios.map((l, k) => l / win[k]!.w);
  const perspective = q.map((v) => v / (q[0]! + q[1]! + q[2]!));
  const used = s.interpolation === 'perspective' ? perspective : areaRatios;
  const point = blend(used, eye as V3[]);
  const blinn = model === 'blinn-phong';
  let terms: OracleTerms | null = null;
  let vertexColors: V3[] | null = null;
  let color: V3;
  if (model === 'gouraud') {
    const atCorners = eye.map((p, k) =>
      lightingOracle(unit(normalEye[k] as V3), p as V3, lightEye, s.material, s.lightColor, false),
    );
    vertexColors = atCorners.map((t) => t.color);
    color = blend(used, vertexColors);
  } else {
    let N: V3;
    if (model === 'flat') {
      const e = eye.map((p) => new Vector3(...p));
      const face = new Vector3().subVectors(e[1]!, e[0]!).cross(new Vector3().subVectors(e[2]!, e[0]!)).normalize();
      if (face.dot(e[0]!) > 0) face.negate();
      N = v3(face);
    } else {
      N = unit(blend(used, normalEye as V3[]));
    }
    terms = lightingOracle(N, point, lightEye, s.material, s.lightColor, blinn);
    color = terms.color;
  }
  return { areaRatios, perspective, win, terms, vertexColors, color, lightEye };
}
