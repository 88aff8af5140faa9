// Proves every MeshErrorCode is produced with a message that says what to fix, that loadMesh never throws synchronously, and that "__proto__" keys change nothing outside the mesh; does NOT cover random corruption (see fuzz.test.ts).
import * as THREE from 'three';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { loadMesh } from '../../../packages/shading-viewports/src/mesh/loadMesh';
import type { MeshSource } from '../../../packages/shading-viewports/src/mesh/MeshSource';
import { MeshError } from '../../../packages/shading-viewports/src/mesh/MeshError';
import { parseCourseMesh } from '../../../packages/shading-viewports/src/mesh/formats/courseJson/parseCourseMesh';
import { expectMeshError, expectMeshErrorSync, fixtureBytes, teapotText, textBytes, triangleCount } from './helpers';

afterEach(() => {
  vi.unstubAllGlobals();
});

const triangle = { vertexPositions: [0, 0, 0, 1, 0, 0, 0, 1, 0] };

describe('MeshError', () => {
  it('is an Error with a name, a stable code and an optional cause', () => {
    const cause = new Error('inner');
    const error = new MeshError('MESH_PARSE', 'outer', { cause });
    expect(error).toBeInstanceOf(Error);
    expect(error.name).toBe('MeshError');
    expect(error.code).toBe('MESH_PARSE');
    expect(error.message).toBe('outer');
    expect(error.cause).toBe(cause);
  });
});

describe('every code', () => {
  it('MESH_FETCH names the URL and the HTTP status', async () => {
    vi.stubGlobal('fetch', async () => new Response('', { status: 500, statusText: 'Internal Server Error' }));
    await expectMeshError(
      loadMesh('/models/a.glb'),
      'MESH_FETCH',
      /"\/models\/a\.glb".*HTTP 500 Internal Server Error/,
    );
  });

  it('MESH_PARSE: broken JSON, a truncated binary STL, binary bytes named .obj', async () => {
    await expectMeshError(
      loadMesh(textBytes('{"vertexPositions": [0, 0,'), { format: 'course-json' }),
      'MESH_PARSE',
      /not valid JSON/,
    );
    const stl = fixtureBytes('cube-binary.stl').slice(0, 300);
    await expectMeshError(
      loadMesh(stl, { format: 'stl' }),
      'MESH_PARSE',
      /header announces 12 triangles, which needs 684 bytes, but the file has 300/,
    );
    await expectMeshError(
      loadMesh(new File([new Uint8Array([0, 1, 2, 3, 200, 255])], 'x.obj')),
      'MESH_PARSE',
      /binary data, not text/,
    );
  });

  it('MESH_FORMAT: unrecognisable bytes, an unknown format option, JSON of another kind, a number', async () => {
    await expectMeshError(
      loadMesh(new Uint8Array([1, 2, 3, 4, 5]).buffer),
      'MESH_FORMAT',
      /\.obj, \.stl, \.ply, \.gltf, \.glb or \.json.*`format` option/,
    );
    await expectMeshError(
      loadMesh(triangle, { format: 'fbx' as never }),
      'MESH_FORMAT',
      /format "fbx" is not one of "course-json"/,
    );
    await expectMeshError(
      loadMesh(textBytes('{"hello": 1}')),
      'MESH_FORMAT',
      /expected course JSON \("vertexPositions", …\)/,
    );
    await expectMeshError(loadMesh(42 as unknown as MeshSource), 'MESH_FORMAT', /cannot read number/);
    const parametric = JSON.stringify(new THREE.BoxGeometry(1, 1, 1).toJSON());
    await expectMeshError(
      loadMesh(textBytes(parametric)),
      'MESH_FORMAT',
      /parametric BoxGeometry.*new THREE\.BufferGeometry\(\)\.copy\(geometry\)\.toJSON\(\)/,
    );
    await expectMeshError(
      loadMesh({ positions: [0, 0, 0] } as unknown as MeshSource),
      'MESH_FORMAT',
      /needs a "vertexPositions" array/,
    );
    await expectMeshError(
      loadMesh({ vertexPositions: 'abc' } as unknown as MeshSource),
      'MESH_FORMAT',
      /"vertexPositions" must be an array of numbers, but it is the string "abc"/,
    );
  });

  it('MESH_INDEX_RANGE says which index, its value and the vertex count', async () => {
    const teapot = JSON.parse(teapotText()) as { indices: number[] };
    teapot.indices[12] = 900;
    await expectMeshError(
      loadMesh(teapot as never),
      'MESH_INDEX_RANGE',
      /indices\[12\] = 900 but the mesh has 792 vertices/,
    );
    await expectMeshError(loadMesh({ ...triangle, indices: [0, 1, -1] }), 'MESH_INDEX_RANGE', /indices\[2\] = -1/);
    await expectMeshError(
      loadMesh({ ...triangle, indices: [0, 1, 1.5] }),
      'MESH_INDEX_RANGE',
      /indices\[2\] = 1\.5.*whole number from 0 to 2/,
    );
    await expectMeshError(
      loadMesh(textBytes('v 0 0 0\nv 1 0 0\nf 1 2 3\n'), { format: 'obj' }),
      'MESH_INDEX_RANGE',
      /line 3: face corner "3" refers to vertex 3, but only 2 "v" lines come before it/,
    );
  });

  it('MESH_LENGTH for each array', async () => {
    await expectMeshError(
      loadMesh({ vertexPositions: [0, 0, 0, 1] }),
      'MESH_LENGTH',
      /"vertexPositions" has 4 numbers, which is not a multiple of 3/,
    );
    await expectMeshError(
      loadMesh({ ...triangle, vertexNormals: [0, 0, 1] }),
      'MESH_LENGTH',
      /"vertexNormals" has 3 numbers but "vertexPositions" has 9/,
    );
    await expectMeshError(
      loadMesh({ ...triangle, vertexTextureCoords: [0, 0, 1] }),
      'MESH_LENGTH',
      /"vertexTextureCoords" has 3 numbers for 3 vertices; give 2 per vertex \(6\)/,
    );
    await expectMeshError(
      loadMesh({ ...triangle, indices: [0, 1] }),
      'MESH_LENGTH',
      /"indices" has 2 entries, which is not a multiple of 3/,
    );
    await expectMeshError(
      loadMesh({ vertexPositions: [0, 0, 0, 1, 0, 0] }),
      'MESH_LENGTH',
      /triangle list, but 2 vertices is not a multiple of 3/,
    );
  });

  it('MESH_EMPTY: no vertices, no triangles, only degenerate triangles, an empty file, a point cloud', async () => {
    await expectMeshError(loadMesh({ vertexPositions: [] }), 'MESH_EMPTY', /no vertices/);
    await expectMeshError(loadMesh({ ...triangle, indices: [] }), 'MESH_EMPTY', /no triangles/);
    await expectMeshError(
      loadMesh({ vertexPositions: [0, 0, 0, 1, 1, 1, 2, 2, 2] }),
      'MESH_EMPTY',
      /no triangle with a non-zero area/,
    );
    await expectMeshError(loadMesh(new ArrayBuffer(0)), 'MESH_EMPTY', /empty \(0 bytes\)/);
    const cloud =
      'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n';
    await expectMeshError(
      loadMesh(textBytes(cloud)),
      'MESH_EMPTY',
      /no faces: it is a point cloud of 3 points\. Show it with mode="points"/,
    );
  });

  it('MESH_TOO_LARGE before allocating: course indices, an STL header, a PLY header, OBJ faces', async () => {
    await expectMeshError(
      loadMesh('teapot', { maxTriangles: 100 }),
      'MESH_TOO_LARGE',
      /992 triangles, more than maxTriangles = 100/,
    );
    // A binary STL header that announces 100 million triangles in a file that really has them would be 5 GB;
    // the check only reads the header, so a consistent 50-triangle file with maxTriangles 10 shows the path.
    await expectMeshError(
      loadMesh(fixtureBytes('sphere-split.stl'), { maxTriangles: 10 }),
      'MESH_TOO_LARGE',
      /528 triangles/,
    );
    const ply =
      'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 4000000000\nproperty list uchar int vertex_indices\nend_header\n';
    await expectMeshError(
      loadMesh(textBytes(ply)),
      'MESH_TOO_LARGE',
      /4,000,000,000 triangles, more than maxTriangles = 5,000,000/,
    );
    await expectMeshError(loadMesh(fixtureBytes('cube-quads.obj'), { maxTriangles: 11 }), 'MESH_TOO_LARGE', /OBJ file/);
    await expectMeshError(
      loadMesh(fixtureBytes('two-meshes.glb'), { maxTriangles: 2 }),
      'MESH_TOO_LARGE',
      /GLB file has 3 triangles/,
    );
  });

  it('MESH_NAN: null, a string, NaN, Infinity, a hole, a float32 overflow — never read as 0', async () => {
    const cases: [unknown, RegExp][] = [
      [null, /vertexPositions\[4\] is null/],
      ['1', /vertexPositions\[4\] is the string "1"/],
      [NaN, /vertexPositions\[4\] is NaN/],
      [Infinity, /vertexPositions\[4\] is Infinity/],
      [1e39, /vertexPositions\[4\] is 1e\+39.*32-bit float/],
    ];
    for (const [value, message] of cases) {
      const positions: unknown[] = [0, 0, 0, 1, 0, 0, 0, 1, 0];
      positions[4] = value;
      await expectMeshError(loadMesh({ vertexPositions: positions as number[] }), 'MESH_NAN', message);
    }
    const holes = [0, 0, 0, 1, 0, 0, 0, 1, 0];
    delete holes[4];
    await expectMeshError(loadMesh({ vertexPositions: holes }), 'MESH_NAN', /vertexPositions\[4\] is missing/);
    await expectMeshError(
      loadMesh({ ...triangle, vertexNormals: [0, 0, 1, 0, 0, 1, 0, 0, null as never] }),
      'MESH_NAN',
      /vertexNormals\[8\] is null/,
    );
    await expectMeshError(
      loadMesh({ ...triangle, indices: [0, 1, null as never] }),
      'MESH_NAN',
      /indices\[2\] is null/,
    );
    await expectMeshError(
      loadMesh(textBytes('v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n'), { format: 'obj' }),
      'MESH_NAN',
      /position 1 .* NaN/,
    );
  });

  it('MESH_UNKNOWN_PRIMITIVE lists the names', async () => {
    await expectMeshError(
      loadMesh('donut'),
      'MESH_UNKNOWN_PRIMITIVE',
      /"donut" is neither a built-in mesh nor a URL; use one of "sphere-low", "sphere", "cube", "cylinder", "hollow-cylinder", "torus", "teapot", "color-triangle"/,
    );
  });

  it('MESH_ABORTED: an already aborted signal, and an abort during the download', async () => {
    const aborted = new AbortController();
    aborted.abort();
    await expectMeshError(loadMesh('teapot', { signal: aborted.signal }), 'MESH_ABORTED', /aborted/);
    await expectMeshError(loadMesh(triangle, { signal: aborted.signal }), 'MESH_ABORTED');
    const controller = new AbortController();
    vi.stubGlobal('fetch', async () => {
      const stream = new ReadableStream<Uint8Array>({
        pull(c) {
          c.enqueue(new Uint8Array(10));
          controller.abort();
        },
      });
      return new Response(stream);
    });
    await expectMeshError(
      loadMesh('a/b.stl', { signal: controller.signal }),
      'MESH_ABORTED',
      /"a\/b\.stl" was aborted/,
    );
  });
});

describe('never anything but a MeshError, never synchronously', () => {
  it('returns a rejected promise for nonsense arguments', async () => {
    let promise: Promise<unknown> | undefined;
    expect(() => {
      promise = loadMesh(undefined as unknown as MeshSource);
    }).not.toThrow();
    await expectMeshError(promise!, 'MESH_FORMAT');
    await expectMeshError(loadMesh(null as unknown as MeshSource), 'MESH_FORMAT');
  });

  it('wraps unexpected exceptions as MESH_PARSE with the original message', async () => {
    const options = {
      get signal(): AbortSignal {
        throw new Error('boom from a getter');
      },
    };
    await expectMeshError(loadMesh(triangle, options), 'MESH_PARSE', /boom from a getter/);
    const geometry = new THREE.BufferGeometry();
    const position = new THREE.Float32BufferAttribute([0, 0, 0, 1, 0, 0, 0, 1, 0], 3);
    Object.defineProperty(position, 'array', {
      get(): never {
        throw new RangeError('attribute exploded');
      },
    });
    geometry.setAttribute('position', position);
    await expectMeshError(loadMesh(geometry), 'MESH_PARSE', /attribute exploded/);
  });

  it('parseCourseMesh throws MeshError synchronously (for workers)', () => {
    expectMeshErrorSync(() => parseCourseMesh('nope'), 'MESH_FORMAT', /must be a JSON object/);
    expect(triangleCount(parseCourseMesh(triangle))).toBe(1);
  });
});

describe('a BufferGeometry with bad numbers', () => {
  /** The sphere with one number or one index changed (a copy: the sphere's own arrays are not touched). */
  function broken(change: { attribute?: string; at?: number; value: number; indexAt?: number }): THREE.BufferGeometry {
    const sphere = new THREE.SphereGeometry(1, 12, 8);
    const geometry = new THREE.BufferGeometry();
    for (const name of ['position', 'normal', 'uv'])
      geometry.setAttribute(name, (sphere.getAttribute(name) as THREE.BufferAttribute).clone());
    const index = (sphere.getIndex() as THREE.BufferAttribute).clone();
    geometry.setIndex(index);
    if (change.attribute)
      (geometry.getAttribute(change.attribute).array as Float32Array)[change.at ?? 0] = change.value;
    if (change.indexAt !== undefined) (index.array as Uint16Array)[change.indexAt] = change.value;
    return geometry;
  }

  it('MESH_NAN names the attribute, the vertex and the value, for NaN and both infinities', async () => {
    await expectMeshError(
      loadMesh(broken({ attribute: 'position', at: 31, value: NaN })),
      'MESH_NAN',
      /position 10 has a component that is NaN/,
    );
    await expectMeshError(
      loadMesh(broken({ attribute: 'normal', at: 3, value: Infinity })),
      'MESH_NAN',
      /normal 1 has a component that is Infinity/,
    );
    await expectMeshError(
      loadMesh(broken({ attribute: 'uv', at: 5, value: -Infinity })),
      'MESH_NAN',
      /texture coordinate 2 has a component that is -Infinity/,
    );
  });

  it('MESH_INDEX_RANGE names the index entry and the vertex count for a Uint16 index past the last vertex', async () => {
    const vertices = new THREE.SphereGeometry(1, 12, 8).getAttribute('position').count;
    await expectMeshError(
      loadMesh(broken({ indexAt: 7, value: vertices })),
      'MESH_INDEX_RANGE',
      new RegExp(`index 7 is ${vertices} but the mesh has ${vertices} vertices`),
    );
  });

  it('a clean copy of the same sphere loads', async () => {
    const geometry = await loadMesh(broken({ value: 0 }));
    expect(triangleCount(geometry)).toBeGreaterThan(0);
  });
});

describe('"__proto__" and friends', () => {
  const prototypeKeys = (): string[] => Object.getOwnPropertyNames(Object.prototype).sort();
  const before = prototypeKeys();

  it('a "__proto__" key in course JSON changes nothing outside the parsed mesh', async () => {
    const text =
      '{"__proto__": {"polluted": true, "vertexNormals": [9]}, "constructor": {"prototype": {"polluted": true}}, "vertexPositions": [0,0,0, 1,0,0, 0,1,0]}';
    const geometry = await loadMesh(textBytes(text));
    expect(triangleCount(geometry)).toBe(1);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(prototypeKeys()).toEqual(before);
  });

  it('mesh data hidden in "__proto__" is not read', async () => {
    await expectMeshError(
      loadMesh(textBytes('{"__proto__": {"vertexPositions": [0,0,0, 1,0,0, 0,1,0]}}'), { format: 'course-json' }),
      'MESH_FORMAT',
      /needs a "vertexPositions" array/,
    );
    const inherited = Object.create({ vertexPositions: [0, 0, 0, 1, 0, 0, 0, 1, 0] }) as object;
    await expectMeshError(loadMesh(inherited as MeshSource), 'MESH_FORMAT');
    expect(({} as Record<string, unknown>).vertexPositions).toBeUndefined();
  });

  it('a polluted Object.prototype does not supply normals', async () => {
    const proto = Object.prototype as Record<string, unknown>;
    proto.vertexNormals = [1, 2];
    try {
      const geometry = await loadMesh({ vertexPositions: [0, 0, 0, 1, 0, 0, 0, 1, 0] });
      expect(geometry.getAttribute('normal').getZ(0)).toBeCloseTo(1);
    } finally {
      delete proto.vertexNormals;
    }
  });

  it('"__proto__" in three JSON attributes and glTF JSON changes nothing', async () => {
    const three = JSON.parse(new TextDecoder().decode(fixtureBytes('box.three.json'))) as {
      data: { attributes: Record<string, unknown> };
    };
    const text = JSON.stringify(three).replace('"attributes":{', '"attributes":{"__proto__":{"polluted":true},');
    expect(triangleCount(await loadMesh(textBytes(text)))).toBe(12);
    const gltf = new TextDecoder()
      .decode(fixtureBytes('two-meshes.gltf'))
      .replace('{', '{"__proto__":{"polluted":true},');
    expect(triangleCount(await loadMesh(textBytes(gltf), { format: 'gltf' }))).toBe(3);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(prototypeKeys()).toEqual(before);
  });
});
