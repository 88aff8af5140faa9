// Property and fuzz tests of the loading paths added for real files: seeded random PLY files (any per-face and
// per-vertex properties, polygons of 3 to 8 corners, extra elements anywhere, binary both ways and ASCII) give exactly
// the fans of their polygons; seeded random point clouds give one unit normal per point; several files in any order
// give the same geometry; seeded corruptions of the new real fixtures only ever give a valid geometry or a MeshError;
// a page that forbids WebAssembly gets the sentence saying what to allow. Does NOT decode Draco (that needs a browser).
import * as THREE from 'three';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { loadMesh } from '../../../packages/shading-viewports/src/mesh/loadMesh';
import type { LoadMeshOptions } from '../../../packages/shading-viewports/src/mesh/LoadMeshOptions';
import type { MeshSource } from '../../../packages/shading-viewports/src/mesh/MeshSource';
import { MeshError } from '../../../packages/shading-viewports/src/mesh/MeshError';
import { corners, expectMeshError, fixtureBytes, realBytes } from './helpers';
import { seededRandom as prng } from '../../oracles/seededRandom';

type Format = 'ascii' | 'binary_little_endian' | 'binary_big_endian';
const TYPES = [
  'char',
  'uchar',
  'short',
  'ushort',
  'int',
  'uint',
  'float',
  'double',
  'int8',
  'uint8',
  'int16',
  'uint16',
  'int32',
  'uint32',
  'float32',
  'float64',
] as const;
const SIZE: Record<string, number> = {
  char: 1,
  uchar: 1,
  int8: 1,
  uint8: 1,
  short: 2,
  ushort: 2,
  int16: 2,
  uint16: 2,
  int: 4,
  uint: 4,
  int32: 4,
  uint32: 4,
  float: 4,
  float32: 4,
  double: 8,
  float64: 8,
};

/** One property of a generated element: a scalar or a list, with a function giving each item's values. */
interface Prop {
  line: string;
  values: (item: number) => { type: string; count?: string; list?: number[]; value?: number };
}

/** A PLY writer of the test's own (not the loader's), for any elements and properties. */
function writePly(format: Format, elements: { name: string; count: number; props: Prop[] }[]): ArrayBuffer {
  const head = ['ply', `format ${format} 1.0`, 'comment written by newPathsFuzz.test.ts'];
  for (const e of elements) {
    head.push(`element ${e.name} ${e.count}`);
    for (const p of e.props) head.push(p.line);
  }
  head.push('end_header', '');
  const headBytes = new TextEncoder().encode(head.join('\n'));
  if (format === 'ascii') {
    const lines: string[] = [];
    for (const e of elements) {
      for (let i = 0; i < e.count; i++) {
        const words: string[] = [];
        for (const p of e.props) {
          const v = p.values(i);
          if (v.list) words.push(String(v.list.length), ...v.list.map(String));
          else words.push(String(v.value));
        }
        lines.push(words.join(' '));
      }
    }
    const body = new TextEncoder().encode(lines.join('\n') + '\n');
    const out = new Uint8Array(headBytes.length + body.length);
    out.set(headBytes);
    out.set(body, headBytes.length);
    return out.buffer;
  }
  const little = format === 'binary_little_endian';
  let size = 0;
  const parts: { type: string; value: number }[] = [];
  for (const e of elements) {
    for (let i = 0; i < e.count; i++) {
      for (const p of e.props) {
        const v = p.values(i);
        if (v.list) {
          parts.push({ type: v.count as string, value: v.list.length });
          for (const x of v.list) parts.push({ type: v.type, value: x });
        } else parts.push({ type: v.type, value: v.value as number });
      }
    }
  }
  for (const part of parts) size += SIZE[part.type]!;
  const body = new DataView(new ArrayBuffer(size));
  let at = 0;
  for (const { type, value } of parts) {
    switch (type) {
      case 'char':
      case 'int8':
        body.setInt8(at, value);
        break;
      case 'uchar':
      case 'uint8':
        body.setUint8(at, value);
        break;
      case 'short':
      case 'int16':
        body.setInt16(at, value, little);
        break;
      case 'ushort':
      case 'uint16':
        body.setUint16(at, value, little);
        break;
      case 'int':
      case 'int32':
        body.setInt32(at, value, little);
        break;
      case 'uint':
      case 'uint32':
        body.setUint32(at, value, little);
        break;
      case 'float':
      case 'float32':
        body.setFloat32(at, value, little);
        break;
      default:
        body.setFloat64(at, value, little);
    }
    at += SIZE[type]!;
  }
  const out = new Uint8Array(headBytes.length + size);
  out.set(headBytes);
  out.set(new Uint8Array(body.buffer), headBytes.length);
  return out.buffer;
}

/** A value of `type` that survives the type (and ASCII): small whole numbers for integers, dyadic fractions for floats. */
function valueOf(type: string, random: () => number): number {
  if (/float|double/.test(type)) return Math.round((random() - 0.5) * 64) / 8;
  if (/^(char|int8)$/.test(type)) return Math.floor(random() * 200) - 100;
  return Math.floor(random() * 100);
}

/** Random extra properties: scalars and lists of any type, with random values. */
function extraProps(random: () => number, prefix: string): Prop[] {
  const props: Prop[] = [];
  const int = (n: number) => Math.floor(random() * n);
  for (let k = int(4); k > 0; k--) {
    const type = TYPES[int(TYPES.length)]!;
    if (random() < 0.5) {
      const values = Array.from({ length: 64 }, () => valueOf(type, random));
      props.push({ line: `property ${type} ${prefix}${k}`, values: (i) => ({ type, value: values[i % 64]! }) });
    } else {
      const count = (['uchar', 'ushort', 'int', 'uint8', 'uint32'] as const)[int(5)]!;
      const lists = Array.from({ length: 64 }, () => Array.from({ length: int(7) }, () => valueOf(type, random)));
      props.push({
        line: `property list ${count} ${type} ${prefix}list${k}`,
        values: (i) => ({ type, count, list: lists[i % 64]! }),
      });
    }
  }
  return props;
}

afterEach(() => {
  vi.unstubAllGlobals();
});

describe('PLY: seeded random files', () => {
  it('300 random files with any extra properties and elements give exactly the fans of their polygons', async () => {
    const random = prng(20261216);
    const int = (n: number) => Math.floor(random() * n);
    for (let round = 0; round < 300; round++) {
      const format = (['ascii', 'binary_little_endian', 'binary_big_endian'] as const)[int(3)]!;
      const vertexCount = 4 + int(30);
      // Positions on a paraboloid, so no polygon of distinct corners has zero area.
      const positions = Array.from({ length: vertexCount }, (_, v) => {
        const x = (v % 7) - 3,
          y = Math.floor(v / 7) - 2;
        return [x, y, (x * x + y * y) / 4];
      });
      const polygons = Array.from({ length: 1 + int(20) }, () => {
        const n = 3 + int(Math.min(6, vertexCount - 2));
        const chosen = new Set<number>();
        while (chosen.size < n) chosen.add(int(vertexCount));
        return [...chosen];
      });
      const positionType = (['float', 'double', 'float32'] as const)[int(3)]!;
      const vertexProps: Prop[] = ['x', 'y', 'z'].map((axis, k) => ({
        line: `property ${positionType} ${axis}`,
        values: (v: number) => ({ type: positionType, value: positions[v]![k]! }),
      }));
      vertexProps.splice(int(4), 0, ...extraProps(random, 'v'));
      const countType = (['uchar', 'uint8', 'int', 'ushort'] as const)[int(4)]!;
      const indexType = (['int', 'uint', 'int32', 'uint32', 'ushort', 'uchar'] as const)[int(6)]!;
      const faceProps: Prop[] = [
        {
          line: `property list ${countType} ${indexType} ${random() < 0.8 ? 'vertex_indices' : 'vertex_index'}`,
          values: (f) => ({ type: indexType, count: countType, list: polygons[f]! }),
        },
      ];
      faceProps.splice(int(2), 0, ...extraProps(random, 'f'));
      const elements = [
        { name: 'vertex', count: vertexCount, props: vertexProps },
        { name: 'face', count: polygons.length, props: faceProps },
      ];
      // Other elements before, between and after.
      for (let k = int(3); k > 0; k--) {
        elements.splice(int(elements.length + 1), 0, {
          name: `other${k}`,
          count: int(5),
          props: extraProps(random, 'o').concat([
            { line: 'property uchar tag', values: () => ({ type: 'uchar', value: 7 }) },
          ]),
        });
      }
      const bytes = writePly(format, elements);
      const where = `round ${round} (${format}, ${elements.map((e) => e.name).join(' ')})`;
      const geometry = await loadMesh(bytes, { format: 'ply' }).catch((error: unknown) => {
        throw new Error(`${where}: ${String(error)}`);
      });
      const expected = polygons
        .flatMap((p) => p.slice(2).flatMap((_, k) => [p[0]!, p[k + 1]!, p[k + 2]!]))
        .map((v) => positions[v]!);
      const p = geometry.getAttribute('position');
      const got = corners(geometry).map((v) => [p.getX(v), p.getY(v), p.getZ(v)]);
      expect(got, where).toEqual(expected);
    }
  });

  it('the generated knots cut short anywhere in the body are MESH_PARSE saying the file is truncated', async () => {
    const random = prng(7);
    const base = fixtureBytes('knot-vcg-binary.ply');
    const ascii = fixtureBytes('knot-vcg-ascii.ply');
    for (let round = 0; round < 60; round++) {
      const source = round % 2 ? ascii : base;
      const cut = Math.floor(1200 + random() * (source.byteLength - 1200 - 20));
      const outcome = await loadMesh(source.slice(0, cut), { format: 'ply' }).then(
        () => 'ok',
        (error: unknown) => (error instanceof MeshError ? `${error.code}: ${error.message}` : String(error)),
      );
      // Said as such ("is truncated"), not as whatever a read past the end would throw.
      expect(outcome, `cut at ${cut}`).toMatch(/^MESH_PARSE: The PLY file is truncated/);
    }
  });
});

describe('point clouds: seeded random', () => {
  it('100 random clouds, with and without normals, in any format: every point kept, every normal a unit vector', async () => {
    const random = prng(99);
    for (let round = 0; round < 100; round++) {
      const count = 1 + Math.floor(random() * 50);
      const withNormals = random() < 0.5;
      const points = Array.from({ length: count }, () => [0, 0, 0].map(() => Math.round((random() - 0.5) * 80) / 8));
      const normals = points.map(() =>
        random() < 0.1 ? [0, 0, 0] : [0, 0, 0].map(() => Math.round((random() - 0.5) * 16) / 8),
      );
      const props: Prop[] = ['x', 'y', 'z'].map((axis, k) => ({
        line: `property float ${axis}`,
        values: (v: number) => ({ type: 'float', value: points[v]![k]! }),
      }));
      if (withNormals)
        props.push(
          ...['nx', 'ny', 'nz'].map((axis, k) => ({
            line: `property float ${axis}`,
            values: (v: number) => ({ type: 'float', value: normals[v]![k]! }),
          })),
        );
      const elements = [{ name: 'vertex', count, props }];
      if (random() < 0.5)
        elements.push({
          name: 'face',
          count: 0,
          props: [
            {
              line: 'property list uchar int vertex_indices',
              values: () => ({ type: 'int', count: 'uchar', list: [] }),
            },
          ],
        });
      const format = (['ascii', 'binary_little_endian', 'binary_big_endian'] as const)[Math.floor(random() * 3)]!;
      const geometry = await loadMesh(writePly(format, elements), { allowPoints: true });
      const p = geometry.getAttribute('position');
      const n = geometry.getAttribute('normal');
      expect(p.count).toBe(count);
      for (let v = 0; v < count; v++) {
        // The ASCII writer prints -0 as 0.
        expect([p.getX(v), p.getY(v), p.getZ(v)].map((x) => x + 0)).toEqual(points[v]!.map((x) => x + 0));
        expect(Math.hypot(n.getX(v), n.getY(v), n.getZ(v))).toBeCloseTo(1, 5);
        const given = new THREE.Vector3(...normals[v]!);
        if (withNormals && given.length() > 0) expect(n.getX(v)).toBeCloseTo(given.normalize().x, 5);
      }
      expect(geometry.getIndex()?.count).toBe(0);
    }
  });
});

describe('several files: seeded random orders and company', () => {
  it('50 random orders, folders and extra files give the same geometry', async () => {
    const random = prng(5);
    const gltf = realBytes('Box/Box.gltf');
    const bin = realBytes('Box/Box0.bin');
    const reference = await loadMesh([new File([gltf], 'Box.gltf'), new File([bin], 'Box0.bin')]);
    const position = Array.from(reference.getAttribute('position').array);
    for (let round = 0; round < 50; round++) {
      const folder = ['', 'model/', 'a/b/c/'][Math.floor(random() * 3)];
      const files = [new File([gltf], `${folder}Box.gltf`), new File([bin], `${folder}Box0.bin`)];
      for (let k = Math.floor(random() * 4); k > 0; k--)
        files.push(new File([new Uint8Array([k])], `${folder}extra${k}.${['png', 'jpg', 'bin', 'mtl'][k % 4]}`));
      for (let k = files.length - 1; k > 0; k--) {
        const j = Math.floor(random() * (k + 1));
        [files[k], files[j]] = [files[j]!, files[k]!];
      }
      const geometry = await loadMesh(files);
      expect(Array.from(geometry.getAttribute('position').array), `round ${round}`).toEqual(position);
    }
  });
});

describe('seeded corruption of the new real fixtures', () => {
  it('300 corruptions resolve to a geometry or reject with a MeshError, never anything else, never a hang', async () => {
    const random = prng(31337);
    const sources: [string, ArrayBuffer, LoadMeshOptions][] = [
      ['pirate.glb', realBytes('pirate.glb'), {}],
      ['texturedknot.ply', realBytes('texturedknot.ply'), {}],
      ['uccello200.ply', realBytes('uccello200.ply'), {}],
      ['knot-vcg-binary.ply', fixtureBytes('knot-vcg-binary.ply'), {}],
      ['knot-vcg-ascii.ply', fixtureBytes('knot-vcg-ascii.ply'), {}],
      ['knot-cloud-normals.ply', fixtureBytes('knot-cloud-normals.ply'), { allowPoints: true }],
      ['Box.gltf', realBytes('Box/Box.gltf'), {}],
    ];
    const failures: string[] = [];
    vi.spyOn(console, 'warn').mockImplementation(() => undefined);
    vi.spyOn(console, 'error').mockImplementation(() => undefined);
    for (let n = 0; n < 300; n++) {
      const [name, original, options] = sources[n % sources.length]!;
      const bytes = new Uint8Array(original.slice(0));
      const int = (k: number) => Math.floor(random() * k);
      let corrupted: Uint8Array<ArrayBuffer> = bytes;
      switch (int(3)) {
        case 0:
          corrupted = bytes.slice(0, int(bytes.length));
          break;
        case 1:
          for (let k = 1 + int(8); k > 0; k--) bytes[int(bytes.length)] = int(256);
          break;
        default: {
          const at = int(bytes.length);
          for (let i = at; i < Math.min(bytes.length, at + 1 + int(64)); i++) bytes[i] = int(256);
        }
      }
      const source: MeshSource =
        name === 'Box.gltf'
          ? [new File([corrupted], name), new File([realBytes('Box/Box0.bin')], 'Box0.bin')]
          : new File([corrupted], name);
      let timer: ReturnType<typeof setTimeout> | undefined;
      const outcome = await Promise.race([
        loadMesh(source, options).then(
          () => 'ok',
          (error: unknown) => (error instanceof MeshError ? 'mesh-error' : `other: ${String(error)}`),
        ),
        new Promise<string>((resolve) => {
          timer = setTimeout(() => resolve('hang'), 5000);
        }),
      ]);
      clearTimeout(timer);
      if (outcome !== 'ok' && outcome !== 'mesh-error') failures.push(`case ${n} (${name}): ${outcome}`);
    }
    vi.restoreAllMocks();
    expect(failures).toEqual([]);
  }, 120_000);
});

describe('a page that forbids WebAssembly (a Content-Security-Policy without wasm-unsafe-eval)', () => {
  const forbid = () => {
    class RefusedModule {
      constructor() {
        throw new WebAssembly.CompileError(
          "WebAssembly.Module(): Refused to compile or instantiate WebAssembly module because 'unsafe-eval' is not an allowed source of script",
        );
      }
    }
    vi.stubGlobal('WebAssembly', { ...WebAssembly, Module: RefusedModule, CompileError: WebAssembly.CompileError });
  };

  it('meshopt: MESH_PARSE saying to add wasm-unsafe-eval to script-src', async () => {
    forbid();
    await expectMeshError(
      loadMesh(realBytes('pirate.glb')),
      'MESH_PARSE',
      /meshopt-compressed .*needs WebAssembly, which this page's Content-Security-Policy forbids: add 'wasm-unsafe-eval' to script-src/,
    );
  });

  it('Draco: the same sentence (checked before any worker or decoder download)', async () => {
    forbid();
    vi.stubGlobal('Worker', class {});
    await expectMeshError(
      loadMesh(realBytes('Box_Draco.glb')),
      'MESH_PARSE',
      /Draco-compressed, and its decoder needs WebAssembly, which this page's Content-Security-Policy forbids: add 'wasm-unsafe-eval' to script-src/,
    );
  });
});
