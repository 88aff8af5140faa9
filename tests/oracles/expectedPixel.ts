// The pixel a viewport should show, computed in Node from the course's equations and nothing of the shaders:
// the same camera and normalisation as the component's contract, a ray through the pixel's centre, and the lighting
// equation evaluated per face (flat), per vertex then interpolated (Gouraud) or per fragment (Phong).
import {
  Matrix3,
  Mesh,
  MeshBasicMaterial,
  PerspectiveCamera,
  Raycaster,
  Triangle,
  Vector2,
  Vector3,
  type BufferGeometry,
} from 'three';
import { phongLighting, type Vec3 } from '../../packages/shading-viewports/src/core/lightingEquation';
import type { PhongMaterial, Rgb } from '../../packages/shading-viewports/src/core/materialPresets';

export interface ExpectedPixelInput {
  geometry: BufferGeometry;
  model: 'flat' | 'gouraud' | 'phong';
  light: Vec3;
  lightColor: Rgb;
  material: PhongMaterial;
  width: number;
  height: number;
  x: number;
  y: number;
}

const tuple = (v: Vector3): Vec3 => [v.x, v.y, v.z];

/** The 8-bit RGB that pixel (x, y) should have and the triangle its centre hits, or null when it misses the mesh. */
export function expectedPixel(input: ExpectedPixelInput): { rgb: [number, number, number]; face: number } | null {
  const { geometry, width, height } = input;
  // Contract: centred on its bounding box, scaled to a unit bounding sphere; camera on +Z at distance 3, fov 45.
  geometry.computeBoundingSphere();
  const sphere = geometry.boundingSphere!;
  const mesh = new Mesh(geometry, new MeshBasicMaterial());
  mesh.scale.setScalar(1 / sphere.radius);
  mesh.position.copy(sphere.center).multiplyScalar(-1 / sphere.radius);
  mesh.updateMatrixWorld(true);
  const camera = new PerspectiveCamera(45, width / height, 0.1, 100);
  camera.position.set(0, 0, 3);
  camera.updateMatrixWorld(true);

  const ndc = new Vector2(((input.x + 0.5) / width) * 2 - 1, -(((input.y + 0.5) / height) * 2 - 1));
  const raycaster = new Raycaster();
  raycaster.setFromCamera(ndc, camera);
  const hit = raycaster.intersectObject(mesh)[0];
  if (!hit || !hit.face) return null;

  const modelView = camera.matrixWorldInverse.clone().multiply(mesh.matrixWorld);
  const normalMatrix = new Matrix3().getNormalMatrix(modelView);
  const position = geometry.getAttribute('position');
  const normal = geometry.getAttribute('normal');
  const corners = [hit.face.a, hit.face.b, hit.face.c];
  const cornerEye = corners.map((i) => new Vector3().fromBufferAttribute(position, i).applyMatrix4(modelView));
  const normalEye = corners.map((i) =>
    new Vector3().fromBufferAttribute(normal, i).applyMatrix3(normalMatrix).normalize(),
  );
  const lightEye = tuple(new Vector3(...input.light).applyMatrix4(camera.matrixWorldInverse));
  const hitEye = hit.point.clone().applyMatrix4(camera.matrixWorldInverse);
  // Barycentric weights of the true ray-triangle intersection are the perspective-correct interpolation weights.
  const weights = new Triangle(...(cornerEye as [Vector3, Vector3, Vector3])).getBarycoord(hitEye, new Vector3())!;
  const w = [weights.x, weights.y, weights.z];
  const shade = (n: Vector3, p: Vector3) =>
    phongLighting(tuple(n), tuple(p), lightEye, input.material, input.lightColor);

  let colour: Rgb;
  if (input.model === 'flat') {
    const face = new Vector3()
      .subVectors(cornerEye[1]!, cornerEye[0]!)
      .cross(new Vector3().subVectors(cornerEye[2]!, cornerEye[0]!))
      .normalize();
    // Derivatives give the normal that faces the viewer.
    if (face.dot(hitEye) > 0) face.negate();
    colour = shade(face, hitEye);
  } else if (input.model === 'gouraud') {
    const vertexColours = corners.map((_, k) => shade(normalEye[k]!, cornerEye[k]!));
    colour = [0, 1, 2].map((c) => vertexColours.reduce((sum, vc, k) => sum + vc[c as 0] * w[k]!, 0)) as unknown as Rgb;
  } else {
    const n = normalEye.reduce((sum, nk, k) => sum.addScaledVector(nk, w[k]!), new Vector3()).normalize();
    colour = shade(n, hitEye);
  }
  return { rgb: colour.map((c) => Math.round(c * 255)) as [number, number, number], face: hit.faceIndex ?? -1 };
}
