import * as THREE from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { MeshError } from '../MeshError';
import { isColorAttribute, readFloats, rgbFloats } from '../build/readFloats';

type AnyAttribute = THREE.BufferAttribute | THREE.InterleavedBufferAttribute;

/**
 * Every triangle mesh under `root` (instances included; lines and points skipped) as one geometry in root space:
 * world transforms applied in Float32 (quantized attributes would clamp), winding flipped under mirroring
 * transforms, attribute sets made compatible (normal / uv / color kept only when every part has them; colours as float
 * RGB, alpha dropped), then merged with
 * BufferGeometryUtils.mergeGeometries. Null when there is no mesh.
 */
export function mergeSceneMeshes(root: THREE.Object3D, label: string): THREE.BufferGeometry | null {
  root.updateMatrixWorld(true);
  const parts: THREE.BufferGeometry[] = [];
  root.traverse((object) => {
    const mesh = object as THREE.Mesh;
    if (mesh.isMesh !== true || !mesh.geometry) return;
    const instanced = (object as THREE.InstancedMesh).isInstancedMesh === true ? (object as THREE.InstancedMesh) : null;
    if (instanced) {
      const instanceMatrix = new THREE.Matrix4();
      for (let i = 0; i < instanced.count; i++) {
        instanced.getMatrixAt(i, instanceMatrix);
        parts.push(part(mesh.geometry, new THREE.Matrix4().multiplyMatrices(mesh.matrixWorld, instanceMatrix)));
      }
    } else {
      parts.push(part(mesh.geometry, mesh.matrixWorld));
    }
  });
  if (parts.length === 0) return null;
  for (const name of ['normal', 'uv', 'color']) {
    if (!parts.every((p) => p.getAttribute(name) !== undefined)) for (const p of parts) p.deleteAttribute(name);
  }
  if (parts.length === 1) return parts[0] as THREE.BufferGeometry;
  const merged = mergeGeometries(parts, false);
  for (const p of parts) p.dispose();
  if (!merged) throw new MeshError('MESH_PARSE', `${label}: its meshes could not be merged into one geometry.`);
  return merged;
}

function part(source: THREE.BufferGeometry, matrix: THREE.Matrix4): THREE.BufferGeometry {
  const position = source.getAttribute('position') as AnyAttribute | undefined;
  const geometry = new THREE.BufferGeometry();
  if (!position || position.itemSize !== 3) {
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(0), 3));
    geometry.setIndex(new THREE.BufferAttribute(new Uint32Array(0), 1));
    return geometry;
  }
  geometry.setAttribute('position', new THREE.BufferAttribute(readFloats(position), 3));
  const normal = source.getAttribute('normal') as AnyAttribute | undefined;
  if (normal && normal.itemSize === 3 && normal.count === position.count)
    geometry.setAttribute('normal', new THREE.BufferAttribute(readFloats(normal), 3));
  const uv = source.getAttribute('uv') as AnyAttribute | undefined;
  if (uv && uv.itemSize === 2 && uv.count === position.count)
    geometry.setAttribute('uv', new THREE.BufferAttribute(readFloats(uv), 2));
  const color = source.getAttribute('color') as AnyAttribute | undefined;
  if (color && isColorAttribute(color, position.count))
    geometry.setAttribute(
      'color',
      new THREE.BufferAttribute(color.itemSize === 3 ? readFloats(color) : rgbFloats(color), 3),
    );
  const sourceIndex = source.getIndex();
  const count = sourceIndex ? sourceIndex.count - (sourceIndex.count % 3) : position.count - (position.count % 3);
  const index = new Uint32Array(count);
  for (let i = 0; i < count; i++) index[i] = sourceIndex ? sourceIndex.getX(i) : i;
  if (matrix.determinant() < 0) {
    for (let i = 0; i < count; i += 3) {
      const b = index[i + 1] as number;
      index[i + 1] = index[i + 2] as number;
      index[i + 2] = b;
    }
  }
  geometry.setIndex(new THREE.BufferAttribute(index, 1));
  geometry.applyMatrix4(matrix);
  return geometry;
}
