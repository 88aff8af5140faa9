// The colour a viewport in mode="colors" should show at a pixel, computed in Node from the contract and nothing of the
// shaders or the reference renderer: the same camera and normalisation, a ray through the pixel's centre, and the
// vertex colours blended by the barycentric weights of the true ray-triangle hit (what perspective-correct
// interpolation computes).
import { Mesh, MeshBasicMaterial, PerspectiveCamera, Raycaster, Vector2, Vector3, type BufferGeometry } from 'three';

/** The 8-bit RGB of pixel (x, y) of a `width` × `height` viewport, or null where its centre misses the mesh. */
export function expectedColor(
  geometry: BufferGeometry,
  width: number,
  height: number,
  x: number,
  y: number,
): [number, number, number] | null {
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
  const raycaster = new Raycaster();
  raycaster.setFromCamera(new Vector2(((x + 0.5) / width) * 2 - 1, -(((y + 0.5) / height) * 2 - 1)), camera);
  const hit = raycaster.intersectObject(mesh)[0];
  if (!hit || !hit.face || !hit.barycoord) return null;
  const color = geometry.getAttribute('color');
  const corners = [hit.face.a, hit.face.b, hit.face.c];
  const weights = [hit.barycoord.x, hit.barycoord.y, hit.barycoord.z];
  const rgb = new Vector3();
  corners.forEach((corner, k) =>
    rgb.add(new Vector3().fromBufferAttribute(color, corner).multiplyScalar(weights[k] as number)),
  );
  return [rgb.x, rgb.y, rgb.z].map((c) => Math.round(Math.min(1, Math.max(0, c)) * 255)) as [number, number, number];
}
