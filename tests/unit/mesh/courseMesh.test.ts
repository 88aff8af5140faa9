// Proves course JSON (object, text bytes, URL, teapot) and BufferGeometry inputs load with validated, unit normals; does NOT test other file formats or pixels.
import * as THREE from 'three';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { loadMesh } from '../../../packages/shading-viewports/src/mesh/loadMesh';
import { parseCourseMesh } from '../../../packages/shading-viewports/src/mesh/formats/courseJson/parseCourseMesh';
import {
  corners,
  expectContract,
  expectMeshError,
  fixtureBytes,
  teapotText,
  textBytes,
  triangleCount,
} from './helpers';

afterEach(() => {
  vi.unstubAllGlobals();
});

describe('course JSON', () => {
  it('reads the teapot with its own normals and uvs, as given', async () => {
    const text = teapotText();
    const json = JSON.parse(text) as {
      vertexPositions: number[];
      vertexNormals: number[];
      vertexTextureCoords: number[];
    };
    const geometry = await loadMesh(textBytes(text));
    expectContract(geometry);
    expect(triangleCount(geometry)).toBe(992);
    const position = geometry.getAttribute('position');
    expect(position.count).toBe(792);
    expect(Array.from(position.array)).toEqual(Array.from(Float32Array.from(json.vertexPositions)));
    expect(Array.from(geometry.getAttribute('normal').array)).toEqual(
      Array.from(Float32Array.from(json.vertexNormals)),
    );
    expect(Array.from(geometry.getAttribute('uv').array)).toEqual(
      Array.from(Float32Array.from(json.vertexTextureCoords)),
    );
    expect(geometry.getIndex()?.array).toBeInstanceOf(Uint16Array);
  });

  it('computes outward unit normals when the file has none (octahedron: normal ≈ position direction)', async () => {
    const geometry = await loadMesh(fixtureBytes('octahedron.course.json'));
    expectContract(geometry);
    expect(triangleCount(geometry)).toBe(8);
    const p = geometry.getAttribute('position');
    const n = geometry.getAttribute('normal');
    // The octahedron's faces meet at 70.5° (dihedral 109.47°), more than the 60° crease: every corner keeps its face normal.
    for (const c of corners(geometry)) {
      const dot = p.getX(c) * n.getX(c) + p.getY(c) * n.getY(c) + p.getZ(c) * n.getZ(c);
      expect(dot).toBeGreaterThan(0.5);
    }
    const smooth = parseCourseMesh(JSON.parse(new TextDecoder().decode(fixtureBytes('octahedron.course.json'))), {
      creaseAngle: 180,
    });
    expect(smooth.getAttribute('position').count).toBe(6);
    const sp = smooth.getAttribute('position');
    const sn = smooth.getAttribute('normal');
    for (let i = 0; i < 6; i++) {
      expect(sp.getX(i) * sn.getX(i) + sp.getY(i) * sn.getY(i) + sp.getZ(i) * sn.getZ(i)).toBeCloseTo(1, 5);
    }
  });

  it('treats positions without indices as a triangle list', async () => {
    const geometry = await loadMesh(fixtureBytes('triangle-list.course.json'));
    expectContract(geometry);
    expect(triangleCount(geometry)).toBe(2);
  });

  it('accepts a course mesh object and keeps given normals and uvs', async () => {
    const geometry = await loadMesh({
      vertexPositions: [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0],
      vertexNormals: [0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1],
      vertexTextureCoords: [0, 0, 1, 0, 1, 1, 0, 1],
      indices: [0, 1, 2, 0, 2, 3],
    });
    expectContract(geometry);
    expect(triangleCount(geometry)).toBe(2);
    expect(geometry.getAttribute('uv').count).toBe(4);
  });

  it('drops degenerate triangles and keeps the rest', async () => {
    const geometry = await loadMesh({
      vertexPositions: [0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0],
      indices: [0, 1, 2, 0, 0, 1, 0, 1, 3],
    });
    expect(triangleCount(geometry)).toBe(1);
  });
});

describe('URL input', () => {
  it('fetches, reports download and parse progress, and uses the .json extension', async () => {
    const body = new Uint8Array(fixtureBytes('octahedron.course.json'));
    const fetchMock = vi.fn(async (_url: string, _init?: RequestInit) => {
      const stream = new ReadableStream<Uint8Array>({
        start(controller) {
          controller.enqueue(body.subarray(0, 50));
          controller.enqueue(body.subarray(50));
          controller.close();
        },
      });
      return new Response(stream, { status: 200, headers: { 'content-length': String(body.length) } });
    });
    vi.stubGlobal('fetch', fetchMock);
    const progress: { phase: string; loaded: number; total?: number }[] = [];
    const geometry = await loadMesh('models/octahedron.json', { onProgress: (p) => progress.push(p) });
    expect(triangleCount(geometry)).toBe(8);
    expect(fetchMock.mock.calls[0]?.[0]).toBe('models/octahedron.json');
    const downloads = progress.filter((p) => p.phase === 'download');
    expect(downloads.at(-1)).toEqual({ phase: 'download', loaded: body.length, total: body.length });
    expect(downloads.length).toBeGreaterThanOrEqual(3);
    expect(progress.at(-1)?.phase).toBe('parse');
  });

  it('rejects HTTP errors with MESH_FETCH naming the URL and the status', async () => {
    vi.stubGlobal('fetch', async () => new Response('nope', { status: 404, statusText: 'Not Found' }));
    await expectMeshError(
      loadMesh('https://example.com/missing.obj'),
      'MESH_FETCH',
      /https:\/\/example\.com\/missing\.obj.*404 Not Found/,
    );
  });

  it('rejects network failures with MESH_FETCH', async () => {
    vi.stubGlobal('fetch', async () => {
      throw new TypeError('fetch failed');
    });
    await expectMeshError(loadMesh('./a.stl'), 'MESH_FETCH', /"\.\/a\.stl".*fetch failed/);
  });

  it('rejects with MESH_ABORTED when the signal fires during the download', async () => {
    const controller = new AbortController();
    vi.stubGlobal(
      'fetch',
      (_url: string, init?: RequestInit) =>
        new Promise((_resolve, reject) => {
          init?.signal?.addEventListener('abort', () => reject(new DOMException('aborted', 'AbortError')));
        }),
    );
    const promise = loadMesh('./slow.obj', { signal: controller.signal });
    controller.abort();
    await expectMeshError(promise, 'MESH_ABORTED', /aborted/);
  });
});

describe('BufferGeometry input', () => {
  it('returns a new geometry sharing the attributes, and never mutates the input', async () => {
    const source = new THREE.SphereGeometry(1, 8, 6);
    const before = {
      attributes: { ...source.attributes },
      index: source.getIndex(),
      version: (source.getAttribute('position') as THREE.BufferAttribute).version,
    };
    const geometry = await loadMesh(source);
    expect(geometry).not.toBe(source);
    expect(geometry.getAttribute('position')).toBe(source.getAttribute('position'));
    expect(geometry.getAttribute('normal')).toBe(source.getAttribute('normal'));
    expect(geometry.getAttribute('uv')).toBe(source.getAttribute('uv'));
    expect(geometry.getIndex()).toBe(source.getIndex());
    expect(source.attributes).toEqual(before.attributes);
    expect(source.getIndex()).toBe(before.index);
    expect((source.getAttribute('position') as THREE.BufferAttribute).version).toBe(before.version);
  });

  it('reads the input arrays in place but leaves every number of them as it was, degenerate triangles dropped or not', async () => {
    for (const withNormals of [true, false]) {
      const sphere = new THREE.SphereGeometry(1, 12, 6); // its pole rows hold zero-area triangles, which are dropped
      const source = new THREE.BufferGeometry();
      for (const name of withNormals ? ['position', 'normal', 'uv'] : ['position', 'uv'])
        source.setAttribute(name, sphere.getAttribute(name));
      const index = sphere.getIndex() as THREE.BufferAttribute;
      index.setX(0, index.getX(1)); // one more degenerate triangle, by its index
      source.setIndex(index);
      const copies = Object.fromEntries(
        Object.entries(source.attributes).map(([name, a]) => [name, Array.from(a.array as Float32Array)]),
      );
      const indexCopy = Array.from(index.array);
      const geometry = await loadMesh(source);
      expect(geometry.getIndex()?.count).toBeLessThan(index.count);
      for (const [name, values] of Object.entries(copies))
        expect(Array.from(source.getAttribute(name).array), `${name}, normals given: ${withNormals}`).toEqual(values);
      expect(Array.from(index.array)).toEqual(indexCopy);
    }
  });

  it('adds computed normals as a new attribute when the input has none', async () => {
    const sphere = new THREE.SphereGeometry(1, 16, 8);
    const source = new THREE.BufferGeometry();
    source.setAttribute('position', sphere.getAttribute('position'));
    source.setIndex(sphere.getIndex());
    const geometry = await loadMesh(source);
    expect(source.getAttribute('normal')).toBeUndefined();
    expect(geometry.getAttribute('position')).toBe(source.getAttribute('position'));
    expectContract(geometry);
    const p = geometry.getAttribute('position');
    const n = geometry.getAttribute('normal');
    for (const c of corners(geometry)) {
      expect(p.getX(c) * n.getX(c) + p.getY(c) * n.getY(c) + p.getZ(c) * n.getZ(c)).toBeGreaterThan(0.95);
    }
  });
});

describe('course JSON key variants of real course files', () => {
  const teapot = JSON.parse(teapotText()) as Record<string, number[]>;
  const renamed = (names: Record<string, string>): Record<string, unknown> =>
    Object.fromEntries(Object.entries(teapot).map(([key, value]) => [names[key] ?? key, value]));
  const arrays = (geometry: THREE.BufferGeometry) => ({
    position: Array.from(geometry.getAttribute('position').array),
    normal: Array.from(geometry.getAttribute('normal').array),
    uv: Array.from(geometry.getAttribute('uv')?.array ?? []),
    index: Array.from(geometry.getIndex()?.array ?? []),
  });

  it.each([
    [{ indices: 'vertexIndices', vertexTextureCoords: 'vertexTextureCoordinates' }],
    [{ indices: 'triangleIndices', vertexTextureCoords: 'vertexTexCoords' }],
    [{ vertexTextureCoords: 'texture_coords' }],
  ])('the teapot with its arrays renamed %o is the same geometry as the teapot', async (names) => {
    const original = arrays(await loadMesh(teapot as never));
    expect(arrays(await loadMesh(renamed(names) as never))).toEqual(original);
    expect(arrays(await loadMesh(textBytes(JSON.stringify(renamed(names)))))).toEqual(original);
  });

  it('an index under an unknown name is an error naming that key, never a triangle soup', async () => {
    const { indices, ...rest } = teapot;
    await expectMeshError(
      loadMesh({ ...rest, faces: indices } as never),
      'MESH_FORMAT',
      /"faces" holds 2,976 whole numbers, which look like triangle indices.*rename it to "indices" \(also read: "vertexIndices", "triangleIndices"\)/,
    );
    await expectMeshError(
      loadMesh(textBytes(JSON.stringify({ ...rest, tris: indices }))),
      'MESH_FORMAT',
      /"tris" holds/,
    );
  });

  it('a soup with other arrays (colour bytes, float data) still loads as a soup', async () => {
    const soup = {
      vertexPositions: [0, 0, 0, 1, 0, 0, 0, 1, 0],
      vertexColors: [255, 0, 0, 0, 255, 0, 0, 0, 255],
      weights: [0.5, 1, 2],
    };
    expect(triangleCount(await loadMesh(soup as never))).toBe(1);
  });

  it('two names for one array are an error naming both', async () => {
    await expectMeshError(
      loadMesh({ vertexPositions: [0, 0, 0, 1, 0, 0, 0, 1, 0], indices: [0, 1, 2], vertexIndices: [0, 1, 2] } as never),
      'MESH_FORMAT',
      /"indices" and "vertexIndices" name the same array/,
    );
  });

  it('messages name the key the file used', async () => {
    await expectMeshError(
      loadMesh({ vertexPositions: [0, 0, 0, 1, 0, 0, 0, 1, 0], vertexIndices: [0, 1, 7] } as never),
      'MESH_INDEX_RANGE',
      /^vertexIndices\[2\] = 7/,
    );
    await expectMeshError(
      loadMesh({ vertexPositions: [0, 0, 0, 1, 0, 0, 0, 1, 0], texture_coords: [0, 1] } as never),
      'MESH_LENGTH',
      /^"texture_coords" has 2 numbers for 3 vertices/,
    );
  });
});
