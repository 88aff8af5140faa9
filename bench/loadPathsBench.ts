// Loading times of the paths added for real files (issue 14), in Node: meshopt glTF, PLY whose faces carry texture
// coordinates, colours and flags (real and generated, up to 200k triangles, against the same mesh without them and
// against three's PLYLoader alone), a 1M-point cloud, several files as one glTF, and course JSON with renamed keys
// (the teapot, and the 1M-triangle file through the byte reader) against the same files with the usual keys.
// Run by bench/loadPaths.mjs through Vite's module runner (this file is TypeScript). Draco needs a browser: the
// runner times it on bench/pages/loadPaths.html.
import { readFileSync } from 'node:fs';
import { TorusKnotGeometry } from 'three';
import { PLYLoader } from 'three/examples/jsm/loaders/PLYLoader.js';
import { loadMesh } from '../packages/shading-viewports/src/mesh/loadMesh';
import type { LoadMeshOptions } from '../packages/shading-viewports/src/mesh/LoadMeshOptions';
import type { MeshSource } from '../packages/shading-viewports/src/mesh/MeshSource';

/** One row of the table: the median of `runs` loads, and the spread. */
export interface LoadRow {
  name: string;
  bytes: number;
  /** Triangles, or points for a cloud. */
  items: number;
  runs: number;
  medianMs: number;
  minMs: number;
  maxMs: number;
}

const root = new URL('..', import.meta.url);
const read = (path: string): ArrayBuffer => {
  const buffer = readFileSync(new URL(path, root));
  return buffer.buffer.slice(buffer.byteOffset, buffer.byteOffset + buffer.byteLength) as ArrayBuffer;
};

/** A binary PLY of a torus knot with `tubular` × `radial` cells, each cell a quad; per-face extras as VCGLIB writes them. */
function knotPly(tubular: number, radial: number, extras: boolean): ArrayBuffer {
  const knot = new TorusKnotGeometry(1, 0.35, tubular, radial);
  const p = knot.getAttribute('position');
  const faces = tubular * radial;
  const head = [
    'ply',
    'format binary_little_endian 1.0',
    `element vertex ${p.count}`,
    'property float x',
    'property float y',
    'property float z',
    `element face ${faces}`,
    'property list uchar int vertex_indices',
  ];
  if (extras)
    head.push(
      'property list uchar float texcoord',
      'property uchar red',
      'property uchar green',
      'property uchar blue',
      'property uchar alpha',
      'property int flags',
    );
  head.push('end_header', '');
  const headBytes = new TextEncoder().encode(head.join('\n'));
  const faceBytes = 1 + 16 + (extras ? 1 + 32 + 4 + 4 : 0);
  const out = new Uint8Array(headBytes.length + p.count * 12 + faces * faceBytes);
  out.set(headBytes);
  const view = new DataView(out.buffer);
  let at = headBytes.length;
  for (let v = 0; v < p.count; v++, at += 12) {
    view.setFloat32(at, p.getX(v), true);
    view.setFloat32(at + 4, p.getY(v), true);
    view.setFloat32(at + 8, p.getZ(v), true);
  }
  for (let j = 0; j < tubular; j++) {
    for (let i = 0; i < radial; i++) {
      const a = j * (radial + 1) + i;
      view.setUint8(at++, 4);
      for (const k of [a, a + radial + 1, a + radial + 2, a + 1]) {
        view.setInt32(at, k, true);
        at += 4;
      }
      if (!extras) continue;
      view.setUint8(at++, 8);
      for (let c = 0; c < 8; c++, at += 4) view.setFloat32(at, c / 8, true);
      for (const byte of [200, 150, 30, 255]) view.setUint8(at++, byte);
      view.setInt32(at, j % 3, true);
      at += 4;
    }
  }
  return out.buffer;
}

/** A binary PLY point cloud of `count` points with normals (on a sphere), no faces. */
function cloudPly(count: number): ArrayBuffer {
  const head = new TextEncoder().encode(
    [
      'ply',
      'format binary_little_endian 1.0',
      `element vertex ${count}`,
      ...['x', 'y', 'z', 'nx', 'ny', 'nz'].map((n) => `property float ${n}`),
      'end_header',
      '',
    ].join('\n'),
  );
  const out = new Uint8Array(head.length + count * 24);
  out.set(head);
  const view = new DataView(out.buffer);
  for (let i = 0; i < count; i++) {
    const z = 1 - (2 * (i + 0.5)) / count;
    const r = Math.sqrt(1 - z * z);
    const phi = i * 2.399963229728653;
    const at = head.length + 24 * i;
    for (const [k, value] of [r * Math.cos(phi), r * Math.sin(phi), z].entries()) {
      view.setFloat32(at + 4 * k, value, true);
      view.setFloat32(at + 12 + 4 * k, value, true);
    }
  }
  return out.buffer;
}

function summarise(name: string, bytes: number, items: number, samples: number[]): LoadRow {
  const sorted = [...samples].sort((a, b) => a - b);
  return {
    name,
    bytes,
    items,
    runs: samples.length,
    medianMs: sorted[Math.floor(sorted.length / 2)] as number,
    minMs: sorted[0] as number,
    maxMs: sorted[sorted.length - 1] as number,
  };
}

/** Times `load` (after one warm-up) `runs` times. */
async function timeLoads(
  name: string,
  bytes: number,
  runs: number,
  load: () => Promise<{ items: number }>,
): Promise<LoadRow> {
  const { items } = await load();
  const samples: number[] = [];
  for (let r = 0; r < runs; r++) {
    const start = performance.now();
    await load();
    samples.push(performance.now() - start);
  }
  return summarise(name, bytes, items, samples);
}

function itemsOf(
  geometry: { getIndex(): { count: number } | null; getAttribute(name: string): { count: number } },
  points = false,
): number {
  if (points) return geometry.getAttribute('position').count;
  const index = geometry.getIndex();
  return (index ? index.count : geometry.getAttribute('position').count) / 3;
}

async function loadRow(
  name: string,
  bytes: ArrayBuffer,
  runs: number,
  options: LoadMeshOptions = {},
  make: (copy: ArrayBuffer) => MeshSource = (copy) => copy,
): Promise<LoadRow> {
  return timeLoads(name, bytes.byteLength, runs, async () => {
    const geometry = await loadMesh(make(bytes.slice(0)), options);
    geometry.dispose();
    return { items: itemsOf(geometry, options.allowPoints) };
  });
}

/** The rows of the Node table; `millionFile` is the 1M-triangle course-JSON file of bench/parseBench.ts, if there is one. */
export async function benchLoadPathsInNode(quick: boolean, millionFile?: string): Promise<LoadRow[]> {
  const runs = quick ? 3 : 15;
  const rows: LoadRow[] = [];
  rows.push(await loadRow('meshopt GLB, pirate.glb (real)', read('tests/fixtures/real/pirate.glb'), runs));
  rows.push(
    await loadRow(
      'PLY binary, texcoord per face, texturedknot.ply (real)',
      read('tests/fixtures/real/texturedknot.ply'),
      runs,
    ),
  );
  rows.push(
    await loadRow(
      'PLY ASCII, texcoord per face, uccello200.ply (real)',
      read('tests/fixtures/real/uccello200.ply'),
      runs,
    ),
  );
  rows.push(
    await loadRow(
      'PLY binary, VCG faces and n-gons, knot-vcg-binary.ply',
      read('tests/fixtures/meshes/knot-vcg-binary.ply'),
      runs,
    ),
  );
  rows.push(
    await loadRow(
      'PLY ASCII, VCG faces and n-gons, knot-vcg-ascii.ply',
      read('tests/fixtures/meshes/knot-vcg-ascii.ply'),
      runs,
    ),
  );
  const big = quick ? [200, 50] : [1000, 100];
  const withExtras = knotPly(big[0]!, big[1]!, true);
  const plain = knotPly(big[0]!, big[1]!, false);
  const tris = 2 * big[0]! * big[1]!;
  rows.push(
    await loadRow(`PLY binary, ${tris / 1000}k triangles as quads, texcoord + RGBA + flags per face`, withExtras, runs),
  );
  rows.push(await loadRow(`PLY binary, the same ${tris / 1000}k triangles, index only`, plain, runs));
  rows.push(
    await timeLoads(
      `three's PLYLoader.parse alone, the ${tris / 1000}k file with per-face data (a soup)`,
      withExtras.byteLength,
      runs,
      async () => {
        const geometry = new PLYLoader().parse(withExtras.slice(0));
        geometry.dispose();
        return { items: geometry.getAttribute('position').count / 3 };
      },
    ),
  );
  const cloud = cloudPly(quick ? 100_000 : 1_000_000);
  rows.push(
    await loadRow(`PLY point cloud, ${quick ? '100k' : '1M'} points with normals (allowPoints)`, cloud, runs, {
      allowPoints: true,
    }),
  );
  rows.push(
    await timeLoads(`three's PLYLoader.parse alone, the same cloud`, cloud.byteLength, runs, async () => {
      const geometry = new PLYLoader().parse(cloud.slice(0));
      geometry.dispose();
      return { items: geometry.getAttribute('position').count };
    }),
  );
  const gltf = read('tests/fixtures/real/Box/Box.gltf');
  const bin = read('tests/fixtures/real/Box/Box0.bin');
  rows.push(
    await loadRow('several files: Box.gltf + Box0.bin (real) as File[]', gltf, runs, {}, (copy) => [
      new File([copy], 'Box.gltf'),
      new File([bin], 'Box0.bin'),
    ]),
  );
  const teapot = readFileSync(new URL('packages/shading-viewports/src/mesh/primitives/teapot.json', root), 'utf8');
  const renamed = teapot
    .replace('"indices"', '"vertexIndices"')
    .replace('"vertexTextureCoords"', '"vertexTextureCoordinates"');
  rows.push(await loadRow('course JSON, teapot', new TextEncoder().encode(teapot).buffer as ArrayBuffer, runs));
  rows.push(
    await loadRow(
      'course JSON, teapot with vertexIndices / vertexTextureCoordinates',
      new TextEncoder().encode(renamed).buffer as ArrayBuffer,
      runs,
    ),
  );
  if (millionFile) {
    const text = readFileSync(millionFile, 'utf8');
    const millionRuns = quick ? 2 : 5;
    rows.push(
      await loadRow(
        'course JSON, 1M triangles (byte reader)',
        new TextEncoder().encode(text).buffer as ArrayBuffer,
        millionRuns,
      ),
    );
    const renamedMillion = text
      .replace('"indices"', '"vertexIndices"')
      .replace('"vertexTextureCoords"', '"vertexTextureCoordinates"');
    rows.push(
      await loadRow(
        'course JSON, 1M triangles, renamed keys (byte reader)',
        new TextEncoder().encode(renamedMillion).buffer as ArrayBuffer,
        millionRuns,
      ),
    );
  }
  return rows;
}
