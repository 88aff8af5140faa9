// Proves each file format (OBJ, STL binary/ASCII, PLY binary/ASCII, GLB, glTF, three JSON) loads with the right triangles, positions and normals, and that format detection works by extension, option and content; does NOT test malformed files (see errors/fuzz tests).
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { loadMesh } from '../../../packages/shading-viewports/src/mesh/loadMesh';
import { sniffFormat } from '../../../packages/shading-viewports/src/mesh/formats/sniffFormat';
import { formatFromName } from '../../../packages/shading-viewports/src/mesh/formats/formatFromName';
import { corners, expectContract, fixtureBytes, triangleCount } from './helpers';

function vec(attribute: THREE.BufferAttribute | THREE.InterleavedBufferAttribute, i: number): THREE.Vector3 {
  return new THREE.Vector3(attribute.getX(i), attribute.getY(i), attribute.getZ(i));
}

/** Each corner's normal against its triangle's face normal. */
function cornerFaceDots(geometry: THREE.BufferGeometry): number[] {
  const p = geometry.getAttribute('position');
  const n = geometry.getAttribute('normal');
  const c = corners(geometry);
  const dots: number[] = [];
  for (let t = 0; t < c.length; t += 3) {
    const [a, b, d] = [c[t]!, c[t + 1]!, c[t + 2]!];
    const face = vec(p, b)
      .sub(vec(p, a))
      .cross(vec(p, d).sub(vec(p, a)))
      .normalize();
    for (const k of [a, b, d]) dots.push(face.dot(vec(n, k)));
  }
  return dots;
}

function positionSet(geometry: THREE.BufferGeometry): Set<string> {
  const p = geometry.getAttribute('position');
  const out = new Set<string>();
  for (let i = 0; i < p.count; i++)
    out.add([p.getX(i), p.getY(i), p.getZ(i)].map((v) => Math.round(v * 1e4) / 1e4 + 0).join(','));
  return out;
}

describe('OBJ', () => {
  it('triangulates quads; the cube keeps hard edges', async () => {
    const geometry = await loadMesh(fixtureBytes('cube-quads.obj'));
    expectContract(geometry);
    expect(triangleCount(geometry)).toBe(12);
    expect(positionSet(geometry).size).toBe(8);
    for (const dot of cornerFaceDots(geometry)) expect(dot).toBeCloseTo(1, 5);
  });

  it('resolves negative indices, triangulates a pentagon, keeps uvs and the given normals', async () => {
    const geometry = await loadMesh(new File([fixtureBytes('quad-vt-vn.obj')], 'quad.obj'));
    expectContract(geometry);
    expect(triangleCount(geometry)).toBe(5);
    expect(geometry.getAttribute('uv')).toBeDefined();
    const n = geometry.getAttribute('normal');
    for (let i = 0; i < n.count; i++) expect([n.getX(i), n.getY(i), n.getZ(i)]).toEqual([0, 0, 1]);
    expect(positionSet(geometry)).toEqual(
      new Set(['0,0,0', '1,0,0', '1,1,0', '0,1,0', '0,0,2', '1,0,2', '1.5,1,2', '0.5,2,2', '-0.5,1,2']),
    );
  });
});

describe('STL', () => {
  it('binary sphere split at every face is welded: smooth, normal ≈ position direction', async () => {
    const geometry = await loadMesh(fixtureBytes('sphere-split.stl'));
    expectContract(geometry);
    expect(triangleCount(geometry)).toBe(528);
    const p = geometry.getAttribute('position');
    const n = geometry.getAttribute('normal');
    expect(p.count).toBe(24 * 11 + 2); // one vertex per position: adjacent faces share normals
    for (let i = 0; i < p.count; i++) expect(vec(p, i).normalize().dot(vec(n, i))).toBeGreaterThan(0.99);
  });

  it.each([['cube-binary.stl'], ['cube-ascii.stl']])(
    '%s: 12 triangles, hard 90° edges with the default crease',
    async (name) => {
      const geometry = await loadMesh(fixtureBytes(name));
      expectContract(geometry);
      expect(triangleCount(geometry)).toBe(12);
      expect(positionSet(geometry)).toEqual(
        new Set(['-1,-1,-1', '-1,-1,1', '-1,1,-1', '-1,1,1', '1,-1,-1', '1,-1,1', '1,1,-1', '1,1,1']),
      );
      expect(geometry.getAttribute('position').count).toBe(24);
      for (const dot of cornerFaceDots(geometry)) expect(dot).toBeCloseTo(1, 5);
    },
  );

  it('a binary STL whose header starts with "solid" is still read as binary (by its size)', async () => {
    const bytes = new Uint8Array(fixtureBytes('cube-binary.stl'));
    bytes.set(new TextEncoder().encode('solid cube                '), 0);
    expect(sniffFormat(bytes)).toBe('stl');
    expect(triangleCount(await loadMesh(bytes.buffer))).toBe(12);
  });
});

describe('PLY', () => {
  it('binary sphere: 120 triangles with the file normals as given', async () => {
    const geometry = await loadMesh(fixtureBytes('sphere-binary.ply'));
    expectContract(geometry);
    expect(triangleCount(geometry)).toBe(120);
    const reference = new THREE.SphereGeometry(1, 12, 6);
    expect(Array.from(geometry.getAttribute('normal').array)).toEqual(
      Array.from(reference.getAttribute('normal').array),
    );
    expect(Array.from(geometry.getAttribute('position').array)).toEqual(
      Array.from(reference.getAttribute('position').array),
    );
  });

  it('ASCII pyramid: the quad base is triangulated, uvs kept, normals computed outward', async () => {
    const geometry = await loadMesh(fixtureBytes('pyramid-ascii.ply'));
    expectContract(geometry);
    expect(triangleCount(geometry)).toBe(6);
    expect(geometry.getAttribute('uv')).toBeDefined();
    for (const dot of cornerFaceDots(geometry)) expect(dot).toBeGreaterThan(0.99);
  });

  it('recomputeNormals replaces the file normals', async () => {
    const given = await loadMesh(fixtureBytes('sphere-binary.ply'));
    const recomputed = await loadMesh(fixtureBytes('sphere-binary.ply'), { recomputeNormals: true });
    expect(recomputed.getAttribute('normal').array).not.toEqual(given.getAttribute('normal').array);
    const p = recomputed.getAttribute('position');
    const n = recomputed.getAttribute('normal');
    for (let i = 0; i < p.count; i++) expect(vec(p, i).normalize().dot(vec(n, i))).toBeGreaterThan(0.97);
  });
});

describe('glTF', () => {
  it.each([['two-meshes.glb'], ['two-meshes.gltf']])(
    '%s: both meshes merged with their world transforms',
    async (name) => {
      const geometry = await loadMesh(fixtureBytes(name));
      expectContract(geometry);
      expect(triangleCount(geometry)).toBe(3);
      // Quad at the origin; triangle scaled by 2, turned 90° about z, moved by (10, 0, 0).
      expect(positionSet(geometry)).toEqual(new Set(['0,0,0', '1,0,0', '1,1,0', '0,1,0', '10,0,0', '10,2,0', '8,0,0']));
      const n = geometry.getAttribute('normal');
      for (let i = 0; i < n.count; i++) expect(n.getZ(i)).toBeCloseTo(1, 6);
    },
  );
});

describe('three.js JSON', () => {
  it('reads BufferGeometry.toJSON() output with its normals and uvs', async () => {
    const geometry = await loadMesh(fixtureBytes('box.three.json'));
    expectContract(geometry);
    expect(triangleCount(geometry)).toBe(12);
    const reference = new THREE.BoxGeometry(1, 2, 3);
    expect(Array.from(geometry.getAttribute('position').array)).toEqual(
      Array.from(reference.getAttribute('position').array),
    );
    expect(Array.from(geometry.getAttribute('normal').array)).toEqual(
      Array.from(reference.getAttribute('normal').array),
    );
    expect(geometry.getAttribute('uv').count).toBe(24);
  });
});

describe('format detection', () => {
  it('reads extensions, ignoring query and hash', () => {
    expect(formatFromName('https://x.org/a/b.OBJ?v=2#top')).toBe('obj');
    expect(formatFromName('m.glb')).toBe('glb');
    expect(formatFromName('m.json')).toBe('json');
    expect(formatFromName('m.txt')).toBeUndefined();
    expect(formatFromName('folder.stl/mesh')).toBeUndefined();
  });

  it.each([
    ['cube-quads.obj', 'obj'],
    ['cube-binary.stl', 'stl'],
    ['cube-ascii.stl', 'stl'],
    ['sphere-binary.ply', 'ply'],
    ['pyramid-ascii.ply', 'ply'],
    ['two-meshes.glb', 'glb'],
    ['two-meshes.gltf', 'json'],
    ['box.three.json', 'json'],
    ['octahedron.course.json', 'json'],
  ])('sniffs %s as %s', (name, format) => {
    expect(sniffFormat(new Uint8Array(fixtureBytes(name)))).toBe(format);
  });

  it('the format option wins over a misleading extension', async () => {
    const file = new File([fixtureBytes('cube-quads.obj')], 'cube.txt');
    expect(triangleCount(await loadMesh(file, { format: 'obj' }))).toBe(12);
    const misnamed = new File([fixtureBytes('cube-ascii.stl')], 'cube.obj');
    expect(triangleCount(await loadMesh(misnamed, { format: 'stl' }))).toBe(12);
  });

  it('a Blob without a name is sniffed', async () => {
    expect(triangleCount(await loadMesh(new Blob([fixtureBytes('sphere-binary.ply')])))).toBe(120);
  });
});
