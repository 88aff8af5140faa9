// Proves malformed input only ever yields a MeshError with the right code (hand-listed cases) or a code at all (seeded random corruption, time-bounded per case), never a hang or another exception; does NOT prove every possible corruption is caught.
import * as THREE from 'three';
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import { loadMesh } from '../../../packages/shading-viewports/src/mesh/loadMesh';
import type { LoadMeshOptions } from '../../../packages/shading-viewports/src/mesh/LoadMeshOptions';
import type { MeshFormat } from '../../../packages/shading-viewports/src/mesh/formats/MeshFormat';
import type { MeshSource } from '../../../packages/shading-viewports/src/mesh/MeshSource';
import { MeshError, type MeshErrorCode } from '../../../packages/shading-viewports/src/mesh/MeshError';
import { fixtureBytes, teapotText, textBytes } from './helpers';
import { seededRandom as mulberry32 } from '../../oracles/seededRandom';

const CODES: readonly MeshErrorCode[] = [
  'MESH_FETCH',
  'MESH_PARSE',
  'MESH_FORMAT',
  'MESH_INDEX_RANGE',
  'MESH_LENGTH',
  'MESH_EMPTY',
  'MESH_TOO_LARGE',
  'MESH_NAN',
  'MESH_UNKNOWN_PRIMITIVE',
  'MESH_ABORTED',
];
const PER_CASE_MS = 5_000;

// Loaders print warnings for broken files; the assertions are about what loadMesh returns.
beforeAll(() => {
  vi.spyOn(console, 'warn').mockImplementation(() => undefined);
  vi.spyOn(console, 'error').mockImplementation(() => undefined);
});
afterAll(() => {
  vi.restoreAllMocks();
});

type Outcome = { ok: true; geometry: THREE.BufferGeometry } | { ok: false; error: unknown } | { hang: true };

async function settle(source: MeshSource, options?: LoadMeshOptions): Promise<Outcome> {
  let timer: ReturnType<typeof setTimeout> | undefined;
  const hang = new Promise<Outcome>((resolve) => {
    timer = setTimeout(() => resolve({ hang: true }), PER_CASE_MS);
  });
  const run = loadMesh(source, options).then(
    (geometry): Outcome => ({ ok: true, geometry }),
    (error: unknown): Outcome => ({ ok: false, error }),
  );
  const outcome = await Promise.race([run, hang]);
  clearTimeout(timer);
  return outcome;
}

/** A geometry loadMesh resolved with must meet the contract, even from corrupted bytes. */
function contractProblem(geometry: THREE.BufferGeometry): string | null {
  const position = geometry.getAttribute('position') as THREE.BufferAttribute | undefined;
  const normal = geometry.getAttribute('normal') as THREE.BufferAttribute | undefined;
  if (!position || !normal) return 'missing position or normal';
  if (!(position.array instanceof Float32Array) || !(normal.array instanceof Float32Array)) return 'not Float32';
  if (normal.count !== position.count) return 'normal count differs';
  for (let i = 0; i < position.array.length; i++) if (!Number.isFinite(position.array[i])) return 'non-finite position';
  for (let i = 0; i < normal.array.length; i++) if (!Number.isFinite(normal.array[i])) return 'non-finite normal';
  const index = geometry.getIndex();
  const count = index ? index.count : position.count;
  if (count === 0 || count % 3 !== 0) return `corner count ${count}`;
  if (index) for (let i = 0; i < index.count; i++) if (index.getX(i) >= position.count) return 'index out of range';
  return null;
}

const text = (s: string): ArrayBuffer => textBytes(s);
const tri = { vertexPositions: [0, 0, 0, 1, 0, 0, 0, 1, 0] };
const course = (extra: Record<string, unknown>): MeshSource => ({ ...tri, ...extra }) as unknown as MeshSource;
const plyHead = (lines: string[]): string => ['ply', ...lines, 'end_header', ''].join('\n');
const plyVertex = ['element vertex 3', 'property float x', 'property float y', 'property float z'];
const plyFace = (n: number | string): string[] => [`element face ${n}`, 'property list uchar int vertex_indices'];
const gltfJson = (patch: (json: Record<string, unknown>) => void): ArrayBuffer => {
  const json = JSON.parse(new TextDecoder().decode(fixtureBytes('two-meshes.gltf'))) as Record<string, unknown>;
  patch(json);
  return text(JSON.stringify(json));
};
const threeJson = (
  patch: (json: {
    data: { attributes: Record<string, { array: unknown[]; type?: string }>; index?: { array: unknown[] } };
  }) => void,
): ArrayBuffer => {
  const json = JSON.parse(new TextDecoder().decode(fixtureBytes('box.three.json'))) as Parameters<typeof patch>[0];
  patch(json);
  return text(JSON.stringify(json));
};
const bytesWith = (name: string, edit: (b: Uint8Array, v: DataView) => void): ArrayBuffer => {
  const b = new Uint8Array(fixtureBytes(name));
  edit(b, new DataView(b.buffer));
  return b.buffer;
};
let seed = 12345;
const garbage = (n: number): Uint8Array<ArrayBuffer> =>
  Uint8Array.from({ length: n }, () => ((seed = (seed * 1103515245 + 12345) >>> 0) >>> 16) & 255);

type Case = [
  name: string,
  source: () => MeshSource,
  options: LoadMeshOptions | undefined,
  expected: MeshErrorCode | 'ok',
];

const CASES: Case[] = [
  // course JSON
  ['truncated JSON text', () => text('{"vertexPositions": [0,0,0, 1,0,0, 0,1'), undefined, 'MESH_PARSE'],
  ['zero bytes', () => new ArrayBuffer(0), undefined, 'MESH_EMPTY'],
  ['empty object as course JSON', () => text('{}'), { format: 'course-json' }, 'MESH_FORMAT'],
  ['array as course JSON', () => text('[0,0,0]'), { format: 'course-json' }, 'MESH_FORMAT'],
  ['null as course JSON', () => text('null'), { format: 'course-json' }, 'MESH_FORMAT'],
  ['vertexPositions is an object', () => course({ vertexPositions: { 0: 1 } }), undefined, 'MESH_FORMAT'],
  ['8 position numbers', () => course({ vertexPositions: [0, 0, 0, 1, 0, 0, 0, 1] }), undefined, 'MESH_LENGTH'],
  ['normals for 2 of 3 vertices', () => course({ vertexNormals: [0, 0, 1, 0, 0, 1] }), undefined, 'MESH_LENGTH'],
  ['5 texture coordinates', () => course({ vertexTextureCoords: [0, 0, 1, 0, 1] }), undefined, 'MESH_LENGTH'],
  ['4 indices', () => course({ indices: [0, 1, 2, 0] }), undefined, 'MESH_LENGTH'],
  ['index = vertex count', () => course({ indices: [0, 1, 3] }), undefined, 'MESH_INDEX_RANGE'],
  ['negative index', () => course({ indices: [0, -1, 2] }), undefined, 'MESH_INDEX_RANGE'],
  ['fractional index', () => course({ indices: [0, 1, 1.5] }), undefined, 'MESH_INDEX_RANGE'],
  ['index 2^32', () => course({ indices: [0, 1, 4294967296] }), undefined, 'MESH_INDEX_RANGE'],
  ['string index', () => course({ indices: [0, '1', 2] }), undefined, 'MESH_NAN'],
  ['null index', () => course({ indices: [0, null, 2] }), undefined, 'MESH_NAN'],
  ['null position (JSON text)', () => text('{"vertexPositions": [0,0,0, 1,null,0, 0,1,0]}'), undefined, 'MESH_NAN'],
  ['string position', () => course({ vertexPositions: [0, 0, 0, 1, '0', 0, 0, 1, 0] }), undefined, 'MESH_NAN'],
  ['NaN position', () => course({ vertexPositions: [0, 0, 0, 1, NaN, 0, 0, 1, 0] }), undefined, 'MESH_NAN'],
  ['-Infinity position', () => course({ vertexPositions: [0, 0, 0, 1, -Infinity, 0, 0, 1, 0] }), undefined, 'MESH_NAN'],
  [
    '1e999 in JSON text (Infinity)',
    () => text('{"vertexPositions": [0,0,0, 1,1e999,0, 0,1,0]}'),
    undefined,
    'MESH_NAN',
  ],
  ['boolean normal', () => course({ vertexNormals: [0, 0, 1, 0, 0, 1, 0, 0, true] }), undefined, 'MESH_NAN'],
  ['empty vertexPositions', () => course({ vertexPositions: [] }), undefined, 'MESH_EMPTY'],
  ['empty indices', () => course({ indices: [] }), undefined, 'MESH_EMPTY'],
  ['all triangles degenerate', () => course({ indices: [0, 0, 1, 1, 2, 2, 0, 1, 1] }), undefined, 'MESH_EMPTY'],
  [
    'more triangles than maxTriangles',
    () => course({ indices: Array.from({ length: 33 }, (_, i) => i % 3) }),
    { maxTriangles: 10 },
    'MESH_TOO_LARGE',
  ],
  [
    'vertexPositions only under "__proto__"',
    () => text('{"__proto__": {"vertexPositions": [0,0,0, 1,0,0, 0,1,0]}}'),
    { format: 'course-json' },
    'MESH_FORMAT',
  ],
  [
    '"__proto__" beside valid data',
    () => text('{"__proto__": {"polluted": 1}, "vertexPositions": [0,0,0, 1,0,0, 0,1,0]}'),
    undefined,
    'ok',
  ],
  [
    '"constructor.prototype" beside valid data',
    () => text('{"constructor": {"prototype": {"polluted": 1}}, "vertexPositions": [0,0,0, 1,0,0, 0,1,0]}'),
    undefined,
    'ok',
  ],
  [
    'invalid UTF-8 as JSON',
    () => new Uint8Array([0x7b, 0xff, 0xfe, 0x7d]).buffer,
    { format: 'course-json' },
    'MESH_PARSE',
  ],
  // STL
  [
    'binary STL missing its last 10 bytes',
    () => fixtureBytes('cube-binary.stl').slice(0, -10),
    { format: 'stl' },
    'MESH_PARSE',
  ],
  ['83-byte STL', () => new Uint8Array(83).buffer, { format: 'stl' }, 'MESH_PARSE'],
  [
    'STL header claiming 10^8 triangles in 84 bytes',
    () => bytesWith('cube-binary.stl', (_b, v) => v.setUint32(80, 1e8, true)).slice(0, 84),
    { format: 'stl' },
    'MESH_PARSE',
  ],
  ['binary STL over maxTriangles', () => fixtureBytes('cube-binary.stl'), { maxTriangles: 11 }, 'MESH_TOO_LARGE'],
  ['ASCII STL without facets', () => text('solid empty\nendsolid empty\n'), undefined, 'MESH_EMPTY'],
  [
    'ASCII STL cut mid-facet',
    () => text(new TextDecoder().decode(fixtureBytes('cube-ascii.stl')).slice(0, 700)),
    undefined,
    'MESH_PARSE',
  ],
  ['random bytes named .stl', () => new File([garbage(1000)], 'mesh.stl'), undefined, 'MESH_PARSE'],
  [
    'binary STL with a NaN coordinate',
    () => bytesWith('cube-binary.stl', (_b, v) => v.setFloat32(84 + 12, NaN, true)),
    undefined,
    'MESH_NAN',
  ],
  [
    'binary STL of zero-area triangles',
    () => bytesWith('cube-binary.stl', (b) => b.fill(0, 84)),
    undefined,
    'MESH_EMPTY',
  ],
  // OBJ
  ['OBJ face index 0', () => text('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n'), undefined, 'MESH_INDEX_RANGE'],
  [
    'OBJ face index past the vertices',
    () => text('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n'),
    undefined,
    'MESH_INDEX_RANGE',
  ],
  [
    'OBJ negative index past the start',
    () => text('v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n'),
    undefined,
    'MESH_INDEX_RANGE',
  ],
  [
    'OBJ uv index out of range',
    () => text('v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n'),
    undefined,
    'MESH_INDEX_RANGE',
  ],
  [
    'OBJ normal index out of range',
    () => text('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n'),
    undefined,
    'MESH_INDEX_RANGE',
  ],
  ['OBJ vertex missing z', () => text('v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n'), undefined, 'MESH_NAN'],
  ['OBJ without faces', () => text('v 0 0 0\nv 1 0 0\nv 0 1 0\n'), undefined, 'MESH_EMPTY'],
  ['OBJ with words as indices', () => text('v 0 0 0\nv 1 0 0\nv 0 1 0\nf a b c\n'), undefined, 'MESH_PARSE'],
  ['random bytes named .obj', () => new File([garbage(500)], 'mesh.obj'), undefined, 'MESH_PARSE'],
  ['OBJ over maxTriangles', () => fixtureBytes('cube-quads.obj'), { maxTriangles: 5 }, 'MESH_TOO_LARGE'],
  // PLY
  ['PLY without end_header', () => text('ply\nformat ascii 1.0\nelement vertex 3\n'), undefined, 'MESH_PARSE'],
  ['PLY binary body cut short', () => fixtureBytes('sphere-binary.ply').slice(0, 700), undefined, 'MESH_PARSE'],
  [
    'PLY header with 4e9 faces',
    () => text(plyHead(['format binary_little_endian 1.0', ...plyVertex, ...plyFace(4e9)])),
    undefined,
    'MESH_TOO_LARGE',
  ],
  [
    'PLY header with 10^8 vertices',
    () =>
      text(
        plyHead([
          'format ascii 1.0',
          'element vertex 100000000',
          'property float x',
          'property float y',
          'property float z',
          ...plyFace(1),
        ]),
      ),
    undefined,
    'MESH_TOO_LARGE',
  ],
  [
    'PLY unknown format',
    () => text(plyHead(['format binary_middle_endian 1.0', ...plyVertex, ...plyFace(1)])),
    undefined,
    'MESH_PARSE',
  ],
  [
    'PLY face index out of range',
    () => text(`${plyHead(['format ascii 1.0', ...plyVertex, ...plyFace(1)])}0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n`),
    undefined,
    'MESH_INDEX_RANGE',
  ],
  [
    'PLY ASCII missing lines',
    () => text(`${plyHead(['format ascii 1.0', ...plyVertex, ...plyFace(1)])}0 0 0\n1 0 0\n`),
    undefined,
    'MESH_PARSE',
  ],
  [
    'PLY without x, y, z',
    () => text(plyHead(['format ascii 1.0', 'element vertex 1', 'property float u', ...plyFace(0)])),
    undefined,
    'MESH_PARSE',
  ],
  [
    'PLY with a negative count',
    () => text(plyHead(['format ascii 1.0', 'element vertex -3'])),
    undefined,
    'MESH_PARSE',
  ],
  // glTF
  ['GLB cut in half', () => fixtureBytes('two-meshes.glb').slice(0, 600), undefined, 'MESH_PARSE'],
  ['GLB version 1', () => bytesWith('two-meshes.glb', (_b, v) => v.setUint32(4, 1, true)), undefined, 'MESH_PARSE'],
  [
    'GLB with random bytes after the magic',
    () => new Uint8Array([0x67, 0x6c, 0x54, 0x46, ...garbage(200)]).buffer,
    undefined,
    'MESH_PARSE',
  ],
  ['glTF asset version 1.0', () => gltfJson((j) => (j.asset = { version: '1.0' })), undefined, 'MESH_PARSE'],
  [
    'glTF without meshes',
    () =>
      gltfJson((j) => {
        delete j.meshes;
        j.nodes = [{}];
        j.scenes = [{ nodes: [0] }];
      }),
    undefined,
    'MESH_EMPTY',
  ],
  [
    'glTF accessor count 10^9',
    () => gltfJson((j) => ((j.accessors as { count: number }[])[2]!.count = 1e9)),
    undefined,
    'MESH_TOO_LARGE',
  ],
  [
    'glTF accessor past its buffer',
    () => gltfJson((j) => ((j.accessors as { count: number }[])[3]!.count = 1000)),
    undefined,
    'MESH_PARSE',
  ],
  [
    'glTF accessor pointing nowhere',
    () =>
      gltfJson(
        (j) =>
          ((
            j.meshes as { primitives: { attributes: { POSITION: number } }[] }[]
          )[1]!.primitives[0]!.attributes.POSITION = 99),
      ),
    undefined,
    'MESH_PARSE',
  ],
  // three.js JSON
  ['three JSON without position', () => threeJson((j) => delete j.data.attributes.position), undefined, 'MESH_FORMAT'],
  [
    'three JSON with null in position',
    () => threeJson((j) => (j.data.attributes.position!.array[5] = null)),
    undefined,
    'MESH_NAN',
  ],
  [
    'three JSON index out of range',
    () => threeJson((j) => (j.data.index!.array[0] = 1000)),
    undefined,
    'MESH_INDEX_RANGE',
  ],
  [
    'three JSON unknown array type',
    () => threeJson((j) => (j.data.attributes.position!.type = 'Float99Array')),
    undefined,
    'MESH_PARSE',
  ],
  // random bytes behind other good extensions
  ['random bytes named .ply', () => new File([garbage(400)], 'mesh.ply'), undefined, 'MESH_PARSE'],
  ['random bytes named .glb', () => new File([garbage(400)], 'mesh.glb'), undefined, 'MESH_PARSE'],
  ['random bytes named .gltf', () => new File([garbage(400)], 'mesh.gltf'), undefined, 'MESH_PARSE'],
  ['random bytes named .json', () => new File([garbage(400)], 'mesh.json'), undefined, 'MESH_PARSE'],
  // anything else
  ['unrecognisable bytes', () => garbage(64).buffer as ArrayBuffer, undefined, 'MESH_FORMAT'],
  ['plain prose', () => text('hello, this is not a mesh'), undefined, 'MESH_FORMAT'],
  ['JSON of another kind', () => text('{"foo": 1}'), undefined, 'MESH_FORMAT'],
  ['a bare word', () => 'bunny', undefined, 'MESH_UNKNOWN_PRIMITIVE'],
  ['a boolean source', () => true as unknown as MeshSource, undefined, 'MESH_FORMAT'],
];

describe('hand-listed malformed inputs', () => {
  it(`has at least 40 cases (${CASES.length})`, () => {
    console.log(`mesh fuzz: ${CASES.length} hand-listed malformed inputs`);
    expect(CASES.length).toBeGreaterThanOrEqual(40);
  });

  it.each(CASES)('%s', async (_name, source, options, expected) => {
    const prototypeBefore = Object.getOwnPropertyNames(Object.prototype).sort();
    const outcome = await settle(source(), options);
    expect('hang' in outcome, 'hung').toBe(false);
    if (expected === 'ok') {
      expect(outcome).toMatchObject({ ok: true });
    } else {
      expect(outcome).toMatchObject({ ok: false });
      const error = (outcome as { error: unknown }).error;
      expect(error).toBeInstanceOf(MeshError);
      expect((error as MeshError).code, (error as MeshError).message).toBe(expected);
      expect((error as MeshError).message.length).toBeGreaterThan(15);
    }
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(Object.getOwnPropertyNames(Object.prototype).sort()).toEqual(prototypeBefore);
  });
});

const SEED = 20261213;
const RANDOM_CASES = 400;
const FORMATS: MeshFormat[] = ['course-json', 'obj', 'stl', 'ply', 'gltf', 'glb', 'three-json'];
const TOKENS = [
  'NaN',
  '-1',
  '1e999',
  'null',
  '"x"',
  '99999999',
  '',
  '-0',
  '0.5',
  '[]',
  '{}',
  '4294967295',
  '"__proto__"',
  ',',
];

function corrupt(original: Uint8Array<ArrayBuffer>, isText: boolean, random: () => number): Uint8Array<ArrayBuffer> {
  const int = (n: number): number => Math.floor(random() * n);
  const b = original.slice();
  switch (int(isText ? 7 : 5)) {
    case 0:
      return b.slice(0, int(b.length)); // truncate
    case 1: {
      for (let k = 1 + int(8); k > 0; k--) b[int(b.length)] = int(256); // flip bytes
      return b;
    }
    case 2: {
      const at = int(b.length);
      for (let i = at; i < Math.min(b.length, at + 1 + int(64)); i++) b[i] = int(256); // overwrite a run
      return b;
    }
    case 3: {
      const at = int(b.length);
      const extra = Uint8Array.from({ length: 1 + int(32) }, () => int(256));
      return new Uint8Array([...b.subarray(0, at), ...extra, ...b.subarray(at)]); // insert
    }
    case 4: {
      const at = int(b.length);
      const slice = b.subarray(at, at + int(200));
      return new Uint8Array([...b.subarray(0, at), ...slice, ...slice, ...b.subarray(at + slice.length)]); // duplicate
    }
    default: {
      // Text: replace a few numbers or words with hostile tokens.
      let s = new TextDecoder().decode(b);
      for (let k = 1 + int(4); k > 0; k--) {
        const matches = [...s.matchAll(/-?\d+(\.\d+)?(e[-+]?\d+)?|[A-Za-z_]+/g)];
        const m = matches[int(matches.length)];
        if (!m || m.index === undefined) break;
        s = s.slice(0, m.index) + (TOKENS[int(TOKENS.length)] ?? '') + s.slice(m.index + m[0].length);
      }
      return new TextEncoder().encode(s);
    }
  }
}

describe('seeded random corruption of valid files', () => {
  const sources: [name: string, bytes: Uint8Array<ArrayBuffer>, isText: boolean][] = [
    ['teapot.json', new TextEncoder().encode(teapotText()), true],
    ['octahedron.course.json', new Uint8Array(fixtureBytes('octahedron.course.json')), true],
    ['quad-normals-uv.course.json', new Uint8Array(fixtureBytes('quad-normals-uv.course.json')), true],
    ['cube-quads.obj', new Uint8Array(fixtureBytes('cube-quads.obj')), true],
    ['quad-vt-vn.obj', new Uint8Array(fixtureBytes('quad-vt-vn.obj')), true],
    ['cube-ascii.stl', new Uint8Array(fixtureBytes('cube-ascii.stl')), true],
    ['cube-binary.stl', new Uint8Array(fixtureBytes('cube-binary.stl')), false],
    ['sphere-split.stl', new Uint8Array(fixtureBytes('sphere-split.stl')), false],
    ['sphere-binary.ply', new Uint8Array(fixtureBytes('sphere-binary.ply')), false],
    ['pyramid-ascii.ply', new Uint8Array(fixtureBytes('pyramid-ascii.ply')), true],
    ['two-meshes.glb', new Uint8Array(fixtureBytes('two-meshes.glb')), false],
    ['two-meshes.gltf', new Uint8Array(fixtureBytes('two-meshes.gltf')), true],
    ['box.three.json', new Uint8Array(fixtureBytes('box.three.json')), true],
  ];

  it(`${RANDOM_CASES} corrupted files resolve to a valid geometry or reject with a MeshError`, async () => {
    const random = mulberry32(SEED);
    const tally = { resolved: 0, rejected: {} as Record<string, number> };
    const failures: string[] = [];
    for (let n = 0; n < RANDOM_CASES; n++) {
      const [name, bytes, isText] = sources[n % sources.length]!;
      const corrupted = corrupt(bytes, isText, random);
      const options: LoadMeshOptions = {};
      if (random() < 0.2) options.format = FORMATS[Math.floor(random() * FORMATS.length)]!;
      if (random() < 0.1) options.recomputeNormals = true;
      const source: MeshSource = random() < 0.5 ? new File([corrupted], name) : (corrupted.buffer as ArrayBuffer);
      const started = performance.now();
      const outcome = await settle(source, options);
      const where = `case ${n} (${name}, seed ${SEED}, ${JSON.stringify(options)})`;
      if ('hang' in outcome) failures.push(`${where}: no answer within ${PER_CASE_MS} ms`);
      else if (outcome.ok) {
        const problem = contractProblem(outcome.geometry);
        if (problem) failures.push(`${where}: resolved with a broken geometry: ${problem}`);
        else tally.resolved++;
        outcome.geometry.dispose();
      } else if (!(outcome.error instanceof MeshError) || !CODES.includes(outcome.error.code)) {
        failures.push(`${where}: rejected with ${String(outcome.error)}`);
      } else {
        tally.rejected[outcome.error.code] = (tally.rejected[outcome.error.code] ?? 0) + 1;
      }
      if (performance.now() - started > PER_CASE_MS)
        failures.push(`${where}: took ${Math.round(performance.now() - started)} ms`);
    }
    console.log(
      `mesh fuzz: ${RANDOM_CASES} seeded random corruptions (seed ${SEED}): ${tally.resolved} resolved, rejected ${JSON.stringify(tally.rejected)}`,
    );
    expect(failures).toEqual([]);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  }, 120_000);
});
