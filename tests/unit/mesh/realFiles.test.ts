// Proves the real files of tests/fixtures/real (and the generated VCG-style PLYs) load with the geometry their bytes
// declare, each checked against something the loader did not compute: three's PLYLoader's own triangles, numbers
// read from the file by the test, the glTF's accessor bounds, the torus knot's area. Draco decoding itself needs a
// browser (a Web Worker): here only its refusal outside one is checked; tests/visual/meshes.spec.ts decodes it.
import * as THREE from 'three';
import { PLYLoader } from 'three/examples/jsm/loaders/PLYLoader.js';
import { describe, expect, it, vi } from 'vitest';
import { loadMesh } from '../../../packages/shading-viewports/src/mesh/loadMesh';
import { isPointCloud } from '../../../packages/shading-viewports/src/mesh/modes/isPointCloud';
import { corners, expectContract, expectMeshError, fixtureBytes, realBytes, triangleCount } from './helpers';

/** Each triangle as the text of its three corner positions (rounded), rotated to start at the smallest: winding kept. */
function triangleKeys(geometry: THREE.BufferGeometry): string[] {
  const p = geometry.getAttribute('position');
  const c = corners(geometry);
  const key = (v: number) =>
    [p.getX(v), p.getY(v), p.getZ(v)].map((x) => (Math.round(x * 1e4) / 1e4 + 0).toFixed(4)).join(',');
  const out: string[] = [];
  for (let t = 0; t + 2 < c.length; t += 3) {
    const k = [key(c[t]!), key(c[t + 1]!), key(c[t + 2]!)];
    const first = k.indexOf([...k].sort()[0]!);
    out.push([k[first], k[(first + 1) % 3], k[(first + 2) % 3]].join(' | '));
  }
  return out.sort();
}

/** The triangles of three's PLYLoader for the same file, zero-area ones left out (the loader drops those). */
function plyLoaderTriangles(bytes: ArrayBuffer): string[] {
  const geometry = new PLYLoader().parse(bytes);
  const p = geometry.getAttribute('position');
  const kept = new THREE.BufferGeometry();
  const keep: number[] = [];
  const c = corners(geometry);
  const v = (i: number) => new THREE.Vector3(p.getX(i), p.getY(i), p.getZ(i));
  for (let t = 0; t < c.length; t += 3) {
    const [a, b, d] = [v(c[t]!), v(c[t + 1]!), v(c[t + 2]!)];
    if (b.clone().sub(a).cross(d.clone().sub(a)).length() > 1e-12) keep.push(c[t]!, c[t + 1]!, c[t + 2]!);
  }
  kept.setAttribute('position', p);
  kept.setIndex(keep);
  return triangleKeys(kept);
}

/** Where the binary body starts: the byte after "end_header\n". */
function bodyStart(bytes: ArrayBuffer): number {
  const head = new TextDecoder('latin1').decode(new Uint8Array(bytes, 0, Math.min(bytes.byteLength, 4096)));
  return head.indexOf('end_header') + 'end_header\n'.length;
}

describe('PLY faces with per-face properties (VCGLIB / MeshLab files)', () => {
  it.each([
    ['texturedknot.ply (MeshLab, binary, texcoord per face, 2880 faces)', 'texturedknot.ply', 2880],
    ['uccello200.ply (MeshLab, ASCII, texcoord per face)', 'uccello200.ply', 199],
    ['cube_att.ply (Draco testdata, ASCII, normals and texcoord)', 'cube_att.ply', 12],
  ])('%s: the triangles three’s PLYLoader reads, on the file’s shared vertices', async (_label, name, faces) => {
    const bytes = realBytes(name);
    const geometry = await loadMesh(bytes.slice(0), { format: 'ply' });
    expectContract(geometry);
    expect(triangleKeys(geometry)).toEqual(plyLoaderTriangles(bytes));
    expect(triangleCount(geometry)).toBeLessThanOrEqual(faces);
    // Indexed over the file's vertices (PLYLoader alone gives three new vertices per face for these files).
    expect(geometry.getIndex()).not.toBeNull();
    expect(geometry.getAttribute('position').count).toBeLessThan(triangleCount(geometry) * 3);
  });

  it('cube_att.ply keeps the normals the file gives', async () => {
    const geometry = await loadMesh(realBytes('cube_att.ply'));
    const n = geometry.getAttribute('normal');
    for (let i = 0; i < n.count; i++) {
      const components = [n.getX(i), n.getY(i), n.getZ(i)].map(Math.abs).sort();
      expect(components).toEqual([0, 0, 1]);
    }
  });

  // The generated knot: quads, pentagons and hexagons with texcoord lists, RGBA bytes and flags per face, and a
  // "material" element after the faces. The expected triangles are the fans of the generator's polygons (its grid
  // rule, written out again here) over three's own torus knot vertices.
  const TUBULAR = 96;
  const RADIAL = 12;
  function expectedKnotTriangles(): number[][] {
    const knot = new THREE.TorusKnotGeometry(1, 0.35, TUBULAR, RADIAL).getAttribute('position');
    const V = (j: number, i: number) => j * (RADIAL + 1) + i;
    const at = (v: number) => [knot.getX(v), knot.getY(v), knot.getZ(v)];
    const triangles: number[][] = [];
    const fan = (polygon: number[]) => {
      for (let k = 2; k < polygon.length; k++)
        triangles.push([...at(polygon[0]!), ...at(polygon[k - 1]!), ...at(polygon[k]!)]);
    };
    for (let j = 0; j < TUBULAR; j++) {
      for (let i = 0; i < RADIAL; i++) {
        const a = V(j, i),
          b = V(j + 1, i),
          c = V(j + 1, i + 1),
          d = V(j, i + 1);
        if (i % 6 === 0 && j % 4 === 0) {
          fan([a, b, c, V(j + 1, i + 2), V(j, i + 2), d]);
          i++;
        } else if (i % 6 === 0 && j % 4 === 2) {
          fan([a, b, c, V(j + 1, i + 2), V(j, i + 2)]);
          i++;
        } else if (j % 2 === 1) fan([a, b, c, d]);
        else {
          fan([a, b, d]);
          fan([b, c, d]);
        }
      }
    }
    return triangles;
  }

  it.each([
    ['knot-vcg-binary.ply', 1e-6],
    ['knot-vcg-ascii.ply', 1e-5],
  ])('%s: every polygon fanned from its first corner, in the file’s order', async (name, tolerance) => {
    const geometry = await loadMesh(fixtureBytes(name));
    expectContract(geometry);
    const expected = expectedKnotTriangles();
    const p = geometry.getAttribute('position');
    const c = corners(geometry);
    expect(c.length / 3).toBe(expected.length);
    let worst = 0;
    expected.forEach((triangle, t) => {
      for (let k = 0; k < 3; k++) {
        const v = c[3 * t + k]!;
        worst = Math.max(
          worst,
          Math.abs(p.getX(v) - triangle[3 * k]!),
          Math.abs(p.getY(v) - triangle[3 * k + 1]!),
          Math.abs(p.getZ(v) - triangle[3 * k + 2]!),
        );
      }
    });
    expect(worst).toBeLessThan(tolerance);
    // PLYLoader alone drops the pentagons and hexagons.
    expect(triangleCount(new PLYLoader().parse(fixtureBytes(name)))).toBeLessThan(expected.length);
  });
});

describe('point clouds', () => {
  it('point_cloud_test_pos_norm.ply (Draco testdata): in triangles mode, MESH_EMPTY says to use points mode', async () => {
    await expectMeshError(
      loadMesh(realBytes('point_cloud_test_pos_norm.ply')),
      'MESH_EMPTY',
      /point cloud of 4 points\. Show it with mode="points"/,
    );
  });

  it('point_cloud_test_pos_norm.ply with allowPoints: its positions, no triangles; its all-zero normals replaced by the direction from the centre', async () => {
    const bytes = realBytes('point_cloud_test_pos_norm.ply');
    const geometry = await loadMesh(bytes.slice(0), { allowPoints: true });
    expect(isPointCloud(geometry)).toBe(true);
    expect(geometry.getIndex()?.count).toBe(0);
    const floats = new Float32Array(bytes.slice(bodyStart(bytes), bodyStart(bytes) + 4 * 6 * 4));
    const p = geometry.getAttribute('position');
    const n = geometry.getAttribute('normal');
    expect(p.count).toBe(4);
    const centre = new THREE.Box3().setFromBufferAttribute(p as THREE.BufferAttribute).getCenter(new THREE.Vector3());
    for (let v = 0; v < 4; v++) {
      expect([p.getX(v), p.getY(v), p.getZ(v)]).toEqual(Array.from(floats.subarray(6 * v, 6 * v + 3)));
      // This file's normals are (0, 0, 0): no direction to light with.
      expect(Array.from(floats.subarray(6 * v + 3, 6 * v + 6))).toEqual([0, 0, 0]);
      const away = new THREE.Vector3(p.getX(v), p.getY(v), p.getZ(v)).sub(centre).normalize();
      expect(n.getX(v)).toBeCloseTo(away.x, 6);
      expect(n.getY(v)).toBeCloseTo(away.y, 6);
      expect(n.getZ(v)).toBeCloseTo(away.z, 6);
    }
  });

  it('float_two_att_point_cloud.ply (ASCII, no face element): the numbers of its text', async () => {
    const bytes = realBytes('float_two_att_point_cloud.ply');
    const text = new TextDecoder().decode(bytes);
    const rows = text
      .slice(text.indexOf('end_header') + 10)
      .trim()
      .split(/\n/)
      .map((line) => line.trim().split(/\s+/).map(Number));
    const geometry = await loadMesh(bytes, { allowPoints: true });
    const p = geometry.getAttribute('position');
    const n = geometry.getAttribute('normal');
    expect(p.count).toBe(rows.length);
    rows.forEach((row, v) => {
      expect([p.getX(v), p.getY(v), p.getZ(v)]).toEqual(row.slice(0, 3).map(Math.fround));
      const file = new THREE.Vector3(row[3], row[4], row[5]).normalize();
      expect(n.getX(v)).toBeCloseTo(file.x, 6);
    });
  });

  it('int_point_cloud.ply (integer coordinates, no normals): each normal points away from the bounding-box centre', async () => {
    const geometry = await loadMesh(realBytes('int_point_cloud.ply'), { allowPoints: true });
    const p = geometry.getAttribute('position');
    const n = geometry.getAttribute('normal');
    const box = new THREE.Box3().setFromBufferAttribute(p as THREE.BufferAttribute);
    const centre = box.getCenter(new THREE.Vector3());
    expect(p.count).toBe(16);
    for (let v = 0; v < p.count; v++) {
      const away = new THREE.Vector3(p.getX(v), p.getY(v), p.getZ(v)).sub(centre);
      const expected = away.length() > 0 ? away.normalize() : new THREE.Vector3(0, 0, 1);
      expect(n.getX(v)).toBeCloseTo(expected.x, 6);
      expect(n.getY(v)).toBeCloseTo(expected.y, 6);
      expect(n.getZ(v)).toBeCloseTo(expected.z, 6);
    }
  });

  it('the generated knot clouds: the knot’s vertices, with its normals when the file has them', async () => {
    const knot = new THREE.TorusKnotGeometry(1, 0.35, 96, 12);
    const withNormals = await loadMesh(fixtureBytes('knot-cloud-normals.ply'), { allowPoints: true });
    const ascii = await loadMesh(fixtureBytes('knot-cloud-ascii.ply'), { allowPoints: true });
    const kp = knot.getAttribute('position');
    const kn = knot.getAttribute('normal');
    for (const geometry of [withNormals, ascii]) expect(geometry.getAttribute('position').count).toBe(kp.count);
    const n = withNormals.getAttribute('normal');
    let worst = 0;
    for (let v = 0; v < kp.count; v++)
      worst = Math.max(
        worst,
        Math.abs(n.getX(v) - kn.getX(v)) + Math.abs(n.getY(v) - kn.getY(v)) + Math.abs(n.getZ(v) - kn.getZ(v)),
      );
    expect(worst).toBeLessThan(1e-5);
  });
});

describe('meshopt glTF (zeux/meshoptimizer demo/pirate.glb: EXT_meshopt_compression with KHR_mesh_quantization)', () => {
  const bytes = realBytes('pirate.glb');
  const json = JSON.parse(
    new TextDecoder().decode(new Uint8Array(bytes, 20, new DataView(bytes).getUint32(12, true))),
  ) as {
    accessors: { count: number; min?: number[]; max?: number[] }[];
    nodes: { translation: number[]; scale: number[] }[];
  };

  it('decodes: the triangle count and bounds its accessors declare, moved by its node', async () => {
    const geometry = await loadMesh(bytes.slice(0));
    expectContract(geometry);
    expect(triangleCount(geometry)).toBe(json.accessors[2]!.count / 3);
    const { translation, scale } = json.nodes[0]!;
    const box = new THREE.Box3().setFromBufferAttribute(geometry.getAttribute('position') as THREE.BufferAttribute);
    const min = json.accessors[0]!.min!.map((m, k) => m * scale[k]! + translation[k]!);
    const max = json.accessors[0]!.max!.map((m, k) => m * scale[k]! + translation[k]!);
    for (let k = 0; k < 3; k++) {
      expect(box.min.getComponent(k)).toBeCloseTo(min[k]!, 4);
      expect(box.max.getComponent(k)).toBeCloseTo(max[k]!, 4);
    }
  });

  it('loads as one file of a list too', async () => {
    const geometry = await loadMesh([new File([bytes.slice(0)], 'pirate.glb')]);
    expect(triangleCount(geometry)).toBe(json.accessors[2]!.count / 3);
  });
});

describe('Draco glTF outside a browser', () => {
  it('Box_Draco.glb (Draco testdata) says that decoding needs a Web Worker', async () => {
    await expectMeshError(
      loadMesh(realBytes('Box_Draco.glb')),
      'MESH_PARSE',
      /Draco-compressed, and decoding it needs a Web Worker/,
    );
  });
});

describe('meshopt buffers moved when packed, Draco decoder download failures, point clouds given back', () => {
  it('pirate.glb as a .gltf whose meshopt data is buffer 1 behind a dummy buffer (data: URIs): the same mesh', async () => {
    const bytes = realBytes('pirate.glb');
    const view = new DataView(bytes);
    const jsonLength = view.getUint32(12, true);
    const json = JSON.parse(new TextDecoder().decode(new Uint8Array(bytes, 20, jsonLength))) as {
      buffers: Record<string, unknown>[];
      bufferViews: {
        buffer: number;
        extensions?: { EXT_meshopt_compression?: { buffer: number; byteOffset?: number } };
      }[];
    };
    const binStart = 20 + jsonLength;
    const bin = new Uint8Array(bytes, binStart + 8, view.getUint32(binStart, true));
    const uri = (data: Uint8Array) => `data:application/octet-stream;base64,${Buffer.from(data).toString('base64')}`;
    // Buffer 0 becomes 12 unrelated bytes, the compressed data buffer 1, the fallback buffer 2.
    json.buffers = [
      { byteLength: 12, uri: uri(new Uint8Array(12).fill(7)) },
      { ...json.buffers[0], uri: uri(bin) },
      json.buffers[1]!,
    ];
    for (const v of json.bufferViews) {
      v.buffer += 1;
      if (v.extensions?.EXT_meshopt_compression) v.extensions.EXT_meshopt_compression.buffer += 1;
    }
    const moved = await loadMesh(new TextEncoder().encode(JSON.stringify(json)).buffer as ArrayBuffer, {
      format: 'gltf',
    });
    const original = await loadMesh(bytes.slice(0));
    expect(Array.from(moved.getAttribute('position').array)).toEqual(
      Array.from(original.getAttribute('position').array),
    );
    expect(Array.from(moved.getIndex()!.array)).toEqual(Array.from(original.getIndex()!.array));
  });

  it('a Draco decoder folder that cannot be reached: MESH_PARSE naming the decoder URL and dracoPath', async () => {
    // A stand-in Worker that answers the page's blob-worker check, as a browser without a CSP does.
    class AnsweringWorker {
      onmessage: ((event: { data: unknown }) => void) | null = null;
      onerror: unknown = null;
      constructor() {
        queueMicrotask(() => this.onmessage?.({ data: 0 }));
      }
      postMessage(): void {}
      terminate(): void {}
    }
    vi.stubGlobal('Worker', AnsweringWorker);
    try {
      await expectMeshError(
        loadMesh(realBytes('Box_Draco.glb'), { dracoPath: 'http://127.0.0.1:9/no-draco/' }),
        'MESH_PARSE',
        /Draco decoder could not be downloaded from "http:\/\/127\.0\.0\.1:9\/no-draco\/draco_(wasm_wrapper\.js|decoder\.wasm)".*dracoPath = "http:\/\/127\.0\.0\.1:9\/no-draco\/" holds draco_wasm_wrapper\.js and draco_decoder\.wasm/,
      );
    } finally {
      vi.unstubAllGlobals();
    }
  });

  it('a point cloud made by loadMesh and given back as a BufferGeometry stays a point cloud', async () => {
    const cloud = await loadMesh(fixtureBytes('knot-cloud-normals.ply'), { allowPoints: true });
    const again = await loadMesh(cloud);
    expect(isPointCloud(again)).toBe(true);
    expect(again.getAttribute('position').count).toBe(cloud.getAttribute('position').count);
    const a = again.getAttribute('normal').array;
    const b = cloud.getAttribute('normal').array;
    let worst = 0;
    for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs((a[i] as number) - (b[i] as number)));
    expect(worst).toBeLessThan(1e-6);
    expect(again.getIndex()?.count).toBe(0);
  });
});
