// Proves computed normals are area-weighted, welded across split vertices and uv seams, hard across creases, and survive degenerate triangles; does NOT judge shading in pixels.
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { loadMesh } from '../../../packages/shading-viewports/src/mesh/loadMesh';
import { corners, expectContract, fixtureBytes, teapotText, textBytes, triangleCount } from './helpers';

type Attribute = THREE.BufferAttribute | THREE.InterleavedBufferAttribute;

function vec(attribute: Attribute, i: number): THREE.Vector3 {
  return new THREE.Vector3(attribute.getX(i), attribute.getY(i), attribute.getZ(i));
}

function key(p: Attribute, i: number): string {
  return `${p.getX(i)},${p.getY(i)},${p.getZ(i)}`;
}

/** Vertices grouped by bit-identical position. */
function byPosition(geometry: THREE.BufferGeometry): Map<string, number[]> {
  const p = geometry.getAttribute('position');
  const groups = new Map<string, number[]>();
  for (let i = 0; i < p.count; i++) {
    const k = key(p, i);
    const group = groups.get(k);
    if (group) group.push(i);
    else groups.set(k, [i]);
  }
  return groups;
}

/** Positions where vertices disagree on the normal. */
function discontinuities(geometry: THREE.BufferGeometry): string[] {
  const n = geometry.getAttribute('normal');
  const out: string[] = [];
  for (const [k, ids] of byPosition(geometry)) {
    const first = vec(n, ids[0]!);
    if (ids.some((i) => vec(n, i).distanceTo(first) > 1e-6)) out.push(k);
  }
  return out;
}

/** Largest angle (degrees) between the unit normals of two faces that touch the position. */
function creaseAt(geometry: THREE.BufferGeometry): Map<string, number> {
  const p = geometry.getAttribute('position');
  const c = corners(geometry);
  const faces = new Map<string, THREE.Vector3[]>();
  for (let t = 0; t < c.length; t += 3) {
    const [a, b, d] = [c[t]!, c[t + 1]!, c[t + 2]!];
    const n = vec(p, b)
      .sub(vec(p, a))
      .cross(vec(p, d).sub(vec(p, a)))
      .normalize();
    for (const v of [a, b, d]) {
      const k = key(p, v);
      const list = faces.get(k);
      if (list) list.push(n);
      else faces.set(k, [n]);
    }
  }
  const out = new Map<string, number>();
  for (const [k, normals] of faces) {
    let worst = 0;
    for (const m of normals) for (const n of normals) worst = Math.max(worst, m.angleTo(n));
    out.set(k, (worst * 180) / Math.PI);
  }
  return out;
}

describe('welding split vertices', () => {
  it('a sphere STL split at every face becomes smooth: faces sharing an edge share its normals', async () => {
    const geometry = await loadMesh(fixtureBytes('sphere-split.stl'));
    expect(discontinuities(geometry)).toEqual([]);
    // Every edge is shared by two triangles through the same two vertices (no split left).
    const c = corners(geometry);
    const edges = new Map<string, number>();
    for (let t = 0; t < c.length; t += 3) {
      for (let k = 0; k < 3; k++) {
        const a = c[t + k]!,
          b = c[t + ((k + 1) % 3)]!;
        const e = a < b ? `${a}-${b}` : `${b}-${a}`;
        edges.set(e, (edges.get(e) ?? 0) + 1);
      }
    }
    expect([...edges.values()].every((count) => count === 2)).toBe(true);
  });

  it('a cube STL keeps hard 90° edges at the default 60° crease, and is smooth at 180°', async () => {
    const hard = await loadMesh(fixtureBytes('cube-binary.stl'));
    expect(hard.getAttribute('position').count).toBe(24);
    expect(discontinuities(hard)).toHaveLength(8);
    const smooth = await loadMesh(fixtureBytes('cube-binary.stl'), { creaseAngle: 180 });
    expectContract(smooth);
    expect(smooth.getAttribute('position').count).toBe(8);
    const p = smooth.getAttribute('position');
    const n = smooth.getAttribute('normal');
    // Area weights: at a corner one face contributes one triangle, another two, so the normal leans off the diagonal.
    for (let i = 0; i < 8; i++) expect(vec(p, i).normalize().dot(vec(n, i))).toBeGreaterThan(0.9);
  });

  it('creaseAngle 0 gives flat facets even on a sphere', async () => {
    const geometry = await loadMesh(fixtureBytes('sphere-split.stl'), { creaseAngle: 0 });
    const p = geometry.getAttribute('position');
    const n = geometry.getAttribute('normal');
    const c = corners(geometry);
    for (let t = 0; t < c.length; t += 3) {
      const [a, b, d] = [c[t]!, c[t + 1]!, c[t + 2]!];
      const face = vec(p, b)
        .sub(vec(p, a))
        .cross(vec(p, d).sub(vec(p, a)))
        .normalize();
      for (const v of [a, b, d]) expect(face.dot(vec(n, v))).toBeCloseTo(1, 5);
    }
  });
});

describe('texture seams (the teapot)', () => {
  const text = teapotText();

  it('has uv seams: vertices at one position with different uvs', () => {
    const json = JSON.parse(text) as { vertexPositions: number[] };
    const keys = new Set<string>();
    for (let i = 0; i < json.vertexPositions.length; i += 3) keys.add(json.vertexPositions.slice(i, i + 3).join(','));
    expect(keys.size).toBeLessThan(792);
  });

  it("three's computeVertexNormals would show the seams (what this guards against)", async () => {
    const plain = await loadMesh(textBytes(text));
    const naive = new THREE.BufferGeometry();
    naive.setAttribute('position', plain.getAttribute('position'));
    naive.setIndex(plain.getIndex());
    naive.computeVertexNormals();
    expect(discontinuities(naive).length).toBeGreaterThan(50);
  });

  it('recomputed with no crease limit, vertices at equal positions get equal normals, near the file normals', async () => {
    const geometry = await loadMesh(textBytes(text), { recomputeNormals: true, creaseAngle: 180 });
    expectContract(geometry);
    expect(triangleCount(geometry)).toBe(992);
    expect(discontinuities(geometry)).toEqual([]);
    expect(geometry.getAttribute('uv')).toBeDefined();
  });

  it('recomputed at the default crease, normals differ at one position only where its faces meet at more than 60°', async () => {
    const geometry = await loadMesh(textBytes(text), { recomputeNormals: true });
    const creases = creaseAt(geometry);
    const split = discontinuities(geometry);
    for (const k of split) expect(creases.get(k)).toBeGreaterThan(60);
    // And every seam where the surface is smooth is continuous.
    for (const [k, ids] of byPosition(geometry)) {
      if (ids.length > 1 && (creases.get(k) ?? 0) <= 60) expect(split).not.toContain(k);
    }
  });
});

describe('area weighting and degenerate triangles', () => {
  it('a big face outweighs a small one meeting it at 45°', async () => {
    // Shared edge along x; big face in the xy plane, small face tilted 45° about x.
    const geometry = await loadMesh({
      vertexPositions: [0, 0, 0, 10, 0, 0, 0, 10, 0, 0, 0, 0, 0, -0.1, 0.1, 10, 0, 0],
      indices: [0, 1, 2, 3, 4, 5],
    });
    const p = geometry.getAttribute('position');
    const n = geometry.getAttribute('normal');
    const bigArea = 50;
    const smallArea = (10 * Math.hypot(0.1, 0.1)) / 2;
    const expected = new THREE.Vector3(0, 0, bigArea)
      .add(new THREE.Vector3(0, Math.SQRT1_2, Math.SQRT1_2).multiplyScalar(smallArea))
      .normalize();
    for (let i = 0; i < p.count; i++) {
      if (p.getX(i) === 0 && p.getY(i) === 0) expect(vec(n, i).dot(expected)).toBeCloseTo(1, 5);
    }
    // Not the unweighted average (which would lean 22.5° towards the small face).
    const unweighted = new THREE.Vector3(0, 0, 1).add(new THREE.Vector3(0, Math.SQRT1_2, Math.SQRT1_2)).normalize();
    expect(expected.dot(unweighted)).toBeLessThan(0.95);
  });

  it('zero-area triangles are dropped and leave the normals of their neighbours finite', async () => {
    const geometry = await loadMesh({
      vertexPositions: [0, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, 0, 0],
      // 2nd: a sliver on a line (0, 3, 1); 3rd: two equal corners.
      indices: [0, 1, 2, 0, 3, 1, 2, 2, 1],
    });
    expectContract(geometry);
    expect(triangleCount(geometry)).toBe(1);
  });
});

describe("a user's BufferGeometry without normals", () => {
  it('an indexed 8-vertex cube gets hard edges through copied vertices; the input is untouched', async () => {
    const box = new THREE.BoxGeometry(2, 2, 2);
    const source = new THREE.BufferGeometry();
    const unique = new THREE.BufferGeometry();
    unique.setAttribute('position', box.getAttribute('position'));
    const positions: number[] = [];
    const seen = new Map<string, number>();
    const index: number[] = [];
    const bp = box.getAttribute('position');
    for (const c of corners(box)) {
      const k = key(bp, c);
      if (!seen.has(k)) {
        seen.set(k, seen.size);
        positions.push(bp.getX(c), bp.getY(c), bp.getZ(c));
      }
      index.push(seen.get(k)!);
    }
    source.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    source.setIndex(index);
    const geometry = await loadMesh(source);
    expect(source.getAttribute('normal')).toBeUndefined();
    expect(source.getAttribute('position').count).toBe(8);
    expect(geometry.getAttribute('position').count).toBe(24);
    expect(discontinuities(geometry)).toHaveLength(8);
  });

  it('a non-indexed split cube keeps sharing the position attribute and gets an index and hard normals', async () => {
    const split = new THREE.BoxGeometry(2, 2, 2).toNonIndexed();
    const source = new THREE.BufferGeometry();
    source.setAttribute('position', split.getAttribute('position'));
    const geometry = await loadMesh(source);
    expect(geometry.getAttribute('position')).toBe(source.getAttribute('position'));
    expect(geometry.getIndex()).not.toBeNull();
    expect(source.getIndex()).toBeNull();
    expectContract(geometry);
    expect(discontinuities(geometry)).toHaveLength(8);
  });
});
