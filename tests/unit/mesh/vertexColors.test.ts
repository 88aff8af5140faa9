// Proves vertex colours reach the geometry as three's `color` attribute (float RGB, 0–1) from every format — course
// JSON (general path and byte reader), PLY, OBJ, glTF COLOR_0, three JSON, a user's BufferGeometry and the built-in
// colour triangle — each against numbers the test reads from the file or writes itself, that they survive welding,
// degenerate-triangle removal, given and computed normals, and that broken colours get their sentence. It does not
// prove how they are drawn (tests/visual/colors.spec.ts and tests/unit/reference/colorsMode.test.ts).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { loadMesh } from '../../../packages/shading-viewports/src/mesh/loadMesh';
import { fromBufferGeometry } from '../../../packages/shading-viewports/src/mesh/build/fromBufferGeometry';
import { readCourseMesh } from '../../../packages/shading-viewports/src/mesh/formats/courseJson/parseCourseMesh';
import { readCourseJsonBytes } from '../../../packages/shading-viewports/src/mesh/formats/courseJson/readCourseJsonBytes';
import { corners, expectContract, expectMeshError, realBytes, textBytes, triangleCount } from './helpers';

const key = (values: ArrayLike<number>, at: number) =>
  [values[at], values[at + 1], values[at + 2]]
    .map((v) => (Math.round((v as number) * 1e5) / 1e5 + 0).toFixed(5))
    .join(',');

/** Each triangle as its three corners' "position = colour", the corners sorted, the triangles sorted: winding-free. */
function cornerColors(geometry: THREE.BufferGeometry): string[] {
  const p = geometry.getAttribute('position');
  const c = geometry.getAttribute('color');
  expect(c, 'a color attribute').toBeDefined();
  const at = (v: number) =>
    `${key([p.getX(v), p.getY(v), p.getZ(v)], 0)} = ${key([c.getX(v), c.getY(v), c.getZ(v)], 0)}`;
  const list = corners(geometry);
  const out: string[] = [];
  for (let t = 0; t + 2 < list.length; t += 3)
    out.push([at(list[t]!), at(list[t + 1]!), at(list[t + 2]!)].sort().join(' | '));
  return out.sort();
}

/** The same from flat arrays written by the test: positions and colours (RGB, already 0–1) per vertex, an index or none. */
function expectedCornerColors(positions: number[], colors: number[], index: number[] | null): string[] {
  const count = index ? index.length : positions.length / 3;
  const v = (i: number) => (index ? index[i]! : i);
  const out: string[] = [];
  for (let t = 0; t < count; t += 3)
    out.push(
      [0, 1, 2]
        .map((k) => `${key(positions, 3 * v(t + k))} = ${key(colors, 3 * v(t + k))}`)
        .sort()
        .join(' | '),
    );
  return out.sort();
}

function expectFloatRgb(geometry: THREE.BufferGeometry): void {
  const color = geometry.getAttribute('color') as THREE.BufferAttribute;
  expect(color.itemSize).toBe(3);
  expect(color.array).toBeInstanceOf(Float32Array);
  expect(color.normalized).toBe(false);
  expect(color.count).toBe(geometry.getAttribute('position').count);
}

// Two triangles sharing an edge, as a soup: the shared corners (0, 0, 0) and (1, 1, 0) have the same colour in both
// triangles at (1, 1, 0) but different ones at (0, 0, 0) — a colour seam that welding must keep.
const SOUP_POSITIONS = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0];
const SOUP_COLORS = [1, 0, 0, 0, 1, 0, 0, 0, 1, 0.25, 0.5, 0.75, 0, 0, 1, 1, 1, 0];

describe('course JSON vertexColors', () => {
  it('3 numbers per vertex become the color attribute, through welding and computed normals, the seam kept', async () => {
    const geometry = await loadMesh({ vertexPositions: SOUP_POSITIONS, vertexColors: SOUP_COLORS });
    expectContract(geometry);
    expectFloatRgb(geometry);
    expect(cornerColors(geometry)).toEqual(expectedCornerColors(SOUP_POSITIONS, SOUP_COLORS, null));
    // Welded: (1, 1, 0) is one vertex (same colour), (0, 0, 0) stays two (two colours): 6 corners, 5 vertices.
    expect(geometry.getAttribute('position').count).toBe(5);
  });

  it('4 numbers per vertex: alpha dropped; with normals given, and with recomputeNormals', async () => {
    const rgba = Array.from({ length: 6 }, (_, v) => [...SOUP_COLORS.slice(3 * v, 3 * v + 3), 0.5]).flat();
    const normals = Array.from({ length: 6 }, () => [0, 0, 1]).flat();
    for (const options of [{}, { recomputeNormals: true }]) {
      const geometry = await loadMesh(
        { vertexPositions: SOUP_POSITIONS, vertexNormals: normals, vertexColors: rgba },
        options,
      );
      expectFloatRgb(geometry);
      expect(cornerColors(geometry)).toEqual(expectedCornerColors(SOUP_POSITIONS, SOUP_COLORS, null));
    }
  });

  it('an indexed mesh keeps each vertex its colour, and a degenerate triangle is dropped with its corners', async () => {
    const positions = [0, 0, 0, 2, 0, 0, 0, 2, 0, 2, 2, 0, 1, 1, 0];
    const colors = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 0, 0.5, 0, 1, 0];
    // The last triangle is degenerate: (0, 0, 0), (1, 1, 0), (2, 2, 0) lie on one line.
    const index = [0, 1, 2, 1, 3, 2, 0, 4, 3];
    const geometry = await loadMesh({ vertexPositions: positions, vertexColors: colors, indices: index });
    expect(triangleCount(geometry)).toBe(2);
    expect(cornerColors(geometry)).toEqual(expectedCornerColors(positions, colors, index.slice(0, 6)));
  });

  it('whole numbers 0–255 throughout are bytes, divided by 255', async () => {
    const bytes = [255, 0, 0, 0, 128, 0, 0, 0, 64];
    const geometry = await loadMesh({ vertexPositions: [0, 0, 0, 1, 0, 0, 0, 1, 0], vertexColors: bytes });
    expect(cornerColors(geometry)).toEqual(
      expectedCornerColors(
        [0, 0, 0, 1, 0, 0, 0, 1, 0],
        bytes.map((b) => b / 255),
        null,
      ),
    );
  });

  it('broken colours get their sentence', async () => {
    const positions = [0, 0, 0, 1, 0, 0, 0, 1, 0];
    await expectMeshError(
      loadMesh({ vertexPositions: positions, vertexColors: [1, 0, 0, 0, 1] }),
      'MESH_LENGTH',
      /^"vertexColors" has 5 numbers for 3 vertices; give 3 per vertex \(red, green, blue: 9\) or 4 \(with alpha: 12\), or leave it out\.$/,
    );
    await expectMeshError(
      loadMesh({ vertexPositions: positions, vertexColors: [255, 0, 0, 0, 0.5, 0, 0, 0, 1] }),
      'MESH_PARSE',
      /^The course mesh: vertexColors\[4\] is 0\.5, but other colour numbers are above 1 \(up to 255\): give every colour as numbers from 0 to 1, or every colour as whole numbers from 0 to 255\.$/,
    );
    await expectMeshError(
      loadMesh({ vertexPositions: positions, vertexColors: [1, 0, 0, 0, 1, 0, 0, 0, 300] }),
      'MESH_PARSE',
      /vertexColors\[8\] is 300, but other colour numbers are above 1/,
    );
    await expectMeshError(
      loadMesh({ vertexPositions: positions, vertexColors: [1, 0, -0.5, 0, 1, 0, 0, 0, 1] }),
      'MESH_PARSE',
      /vertexColors\[2\] is -0\.5; a colour's red, green and blue are from 0 to 1 .*never negative/,
    );
    await expectMeshError(
      loadMesh({ vertexPositions: positions, vertexColors: [1, 0, 0, 0, '1', 0, 0, 0, 1] } as never),
      'MESH_NAN',
      /vertexColors\[4\] is the string "1"/,
    );
    await expectMeshError(
      loadMesh({ vertexPositions: positions, vertexColors: 'red' } as never),
      'MESH_FORMAT',
      /"vertexColors" must be an array of numbers/,
    );
  });

  it('the byte reader reads the same colours bit for bit, and declines what the general path refuses', () => {
    const cases = [
      { vertexPositions: SOUP_POSITIONS, vertexColors: SOUP_COLORS },
      {
        vertexPositions: SOUP_POSITIONS,
        vertexColors: SOUP_COLORS.map((c) => Math.round(c * 255)),
        indices: [0, 1, 2, 3, 4, 5],
      },
      {
        vertexPositions: SOUP_POSITIONS,
        vertexColors: Array.from({ length: 24 }, (_, i) => (i % 4 === 3 ? 1 : SOUP_COLORS[i - Math.floor(i / 4)]!)),
      },
    ];
    for (const data of cases) {
      const fast = readCourseJsonBytes(new TextEncoder().encode(JSON.stringify(data)));
      const general = readCourseMesh(data);
      expect(fast?.colors, JSON.stringify(data)).toEqual(general.colors);
      expect(general.colors).toBeInstanceOf(Float32Array);
    }
    for (const colors of [
      [1, 0, 0],
      [255, 0.5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
      [-1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0],
    ]) {
      expect(
        readCourseJsonBytes(
          new TextEncoder().encode(JSON.stringify({ vertexPositions: SOUP_POSITIONS, vertexColors: colors })),
        ),
      ).toBeUndefined();
    }
  });

  it('a file of 1 MB or more (the byte reader on this thread, as Node has no Worker) keeps its colours', async () => {
    // A strip of 20 000 triangles with a colour computed from each vertex's position.
    const positions: number[] = [];
    const colors: number[] = [];
    for (let i = 0; i < 10_001; i++) {
      for (const y of [0, 1]) {
        positions.push(i / 100, y, 0);
        colors.push((i % 256) / 255, y, ((i * 7) % 256) / 255);
      }
    }
    const index: number[] = [];
    for (let i = 0; i < 10_000; i++) index.push(2 * i, 2 * i + 2, 2 * i + 1, 2 * i + 1, 2 * i + 2, 2 * i + 3);
    const text = JSON.stringify({ vertexPositions: positions, vertexColors: colors, indices: index });
    expect(text.length).toBeGreaterThan(1_000_000);
    const geometry = await loadMesh(textBytes(text), { format: 'course-json' });
    expect(cornerColors(geometry)).toEqual(expectedCornerColors(positions, colors, index));
  });
});

describe('colours of files', () => {
  it("PLY (google/draco's test_pos_color_ascii.ply): each vertex's uchar red, green, blue / 255, dark shades kept", async () => {
    const text = new TextDecoder().decode(realBytes('test_pos_color_ascii.ply'));
    const body = text
      .slice(text.indexOf('end_header\n') + 'end_header\n'.length)
      .trim()
      .split('\n');
    const vertices = body.slice(0, 114).map((line) => line.split(' ').map(Number));
    const faces = body.slice(114).map((line) => line.split(' ').map(Number).slice(1));
    const positions = vertices.flatMap((v) => v.slice(0, 3).map(Math.fround));
    const colors = vertices.flatMap((v) => v.slice(3, 6).map((b) => b! / 255));
    const geometry = await loadMesh(realBytes('test_pos_color_ascii.ply'), { format: 'ply' });
    expectContract(geometry);
    expectFloatRgb(geometry);
    expect(cornerColors(geometry)).toEqual(expectedCornerColors(positions, colors, faces.flat()));
    // The vertex coloured (4, 0, 2): three's sRGB-to-linear conversion would have made it (0, 0, 0).
    expect(cornerColors(geometry).join('\n')).toContain(`= ${key([4 / 255, 0, 2 / 255], 0)}`);
  });

  it('binary PLY with float colours: taken as they are', async () => {
    const header =
      'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nproperty float red\nproperty float green\nproperty float blue\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n';
    const head = new TextEncoder().encode(header);
    const vertexData = new Float32Array([0, 0, 0, 0.2, 0.4, 0.6, 1, 0, 0, 0.9, 0.1, 0.05, 0, 1, 0, 0.5, 0.5, 0.5]);
    const face = new Uint8Array([3, 0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0]);
    const bytes = new Uint8Array(head.length + vertexData.byteLength + face.length);
    bytes.set(head, 0);
    bytes.set(new Uint8Array(vertexData.buffer), head.length);
    bytes.set(face, head.length + vertexData.byteLength);
    const geometry = await loadMesh(bytes.buffer, { format: 'ply' });
    const all = Array.from(vertexData);
    const pick = (from: number) => [0, 1, 2].flatMap((v) => all.slice(6 * v + from, 6 * v + from + 3));
    expect(cornerColors(geometry)).toEqual(expectedCornerColors(pick(0), pick(3), [0, 1, 2]));
  });

  it('OBJ (assimp\'s cube_with_vertexcolors.obj): each corner the colour of its "v" line', async () => {
    const text = new TextDecoder().decode(realBytes('cube_with_vertexcolors.obj'));
    const vLines = text
      .split('\n')
      .filter((line) => line.startsWith('v '))
      .map((line) => line.trim().split(/\s+/).slice(1).map(Number));
    const faces = text
      .split('\n')
      .filter((line) => line.startsWith('f '))
      .flatMap((line) =>
        line
          .trim()
          .split(/\s+/)
          .slice(1)
          .map((corner) => Number(corner.split('/')[0]) - 1),
      );
    const geometry = await loadMesh(realBytes('cube_with_vertexcolors.obj'), { format: 'obj' });
    expectContract(geometry);
    expectFloatRgb(geometry);
    expect(cornerColors(geometry)).toEqual(
      expectedCornerColors(
        vLines.flatMap((v) => v.slice(0, 3)),
        vLines.flatMap((v) => v.slice(3, 6)),
        faces,
      ),
    );
  });

  it("OBJ: colours for some vertices only (assimp's only_a_part_of_vertexcolors.obj) get a sentence; 0–255 ones are bytes", async () => {
    await expectMeshError(
      loadMesh(realBytes('only_a_part_of_vertexcolors.obj'), { format: 'obj' }),
      'MESH_PARSE',
      /^The OBJ file gives a colour \("v x y z r g b"\) to 2 of its 5 vertices, starting at line 4, and none to the others \(the first at line 3\); give every "v" line a colour, or none\.$/,
    );
    const geometry = await loadMesh(textBytes('v 0 0 0 255 0 0\nv 1 0 0 0 255 0\nv 0 1 0 0 0 51\nf 1 2 3\n'), {
      format: 'obj',
    });
    expect(cornerColors(geometry)).toEqual(
      expectedCornerColors([0, 0, 0, 1, 0, 0, 0, 1, 0], [1, 0, 0, 0, 1, 0, 0, 0, 0.2], null),
    );
    await expectMeshError(
      loadMesh(textBytes('v 0 0 0 255 0 0\nv 1 0 0 0 0.5 0\nv 0 1 0 0 0 1\nf 1 2 3\n'), { format: 'obj' }),
      'MESH_PARSE',
      /a colour number of a "v" line is 0\.5, but other colour numbers are above 1/,
    );
  });

  it("glTF COLOR_0 (Khronos's BoxVertexColors, float RGB equal to the positions): read, encoded to sRGB", async () => {
    const json = JSON.parse(
      readFileSync(fileURLToPath(new URL('../../fixtures/real/BoxVertexColors.gltf', import.meta.url)), 'utf8'),
    );
    const data = Buffer.from((json.buffers[0].uri as string).split(',')[1]!, 'base64');
    const floats = new Float32Array(data.buffer.slice(data.byteOffset + 72, data.byteOffset + 936));
    const index = Array.from(new Uint16Array(data.buffer.slice(data.byteOffset, data.byteOffset + 72)));
    const positions = Array.from(floats.slice(0, 72));
    const colors = Array.from(floats.slice(144, 216));
    // Its colours are 0 or 1 in every channel, which sRGB encoding keeps.
    expect(colors.every((c) => c === 0 || c === 1)).toBe(true);
    const geometry = await loadMesh(realBytes('BoxVertexColors.gltf'), { format: 'gltf' });
    expectFloatRgb(geometry);
    expect(cornerColors(geometry)).toEqual(expectedCornerColors(positions, colors, index));
  });

  it('glTF COLOR_0 as normalized bytes and shorts, RGBA: alpha dropped, linear encoded to sRGB by the formula', async () => {
    const srgb = (c: number) => (c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055);
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    for (const [componentType, Type, max] of [
      [5121, Uint8Array, 255],
      [5123, Uint16Array, 65535],
    ] as const) {
      const raw = [
        max,
        0,
        0,
        max,
        Math.round(max / 2),
        Math.round(max / 5),
        0,
        max,
        0,
        0,
        Math.round(max / 100),
        max,
        0,
      ];
      const colors = new Type(raw.slice(0, 12));
      const buffer = Buffer.concat([Buffer.from(positions.buffer), Buffer.from(colors.buffer)]);
      const gltf = {
        asset: { version: '2.0' },
        buffers: [
          { byteLength: buffer.length, uri: `data:application/octet-stream;base64,${buffer.toString('base64')}` },
        ],
        bufferViews: [
          { buffer: 0, byteOffset: 0, byteLength: 36 },
          { buffer: 0, byteOffset: 36, byteLength: colors.byteLength },
        ],
        accessors: [
          { bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] },
          { bufferView: 1, componentType, normalized: true, count: 3, type: 'VEC4' },
        ],
        meshes: [{ primitives: [{ attributes: { POSITION: 0, COLOR_0: 1 } }] }],
        nodes: [{ mesh: 0 }],
        scenes: [{ nodes: [0] }],
        scene: 0,
      };
      const geometry = await loadMesh(textBytes(JSON.stringify(gltf)), { format: 'gltf' });
      expectFloatRgb(geometry);
      // Each vertex, found by its position, has the encoded colour (three's encoding rounds the exponent 1 / 2.4 to
      // 0.41666: within 1e-5, a thousandth of a level).
      const p = geometry.getAttribute('position');
      const c = geometry.getAttribute('color');
      expect(p.count).toBe(3);
      for (let i = 0; i < 3; i++) {
        const v = [0, 1, 2].find((k) => p.getX(i) === positions[3 * k] && p.getY(i) === positions[3 * k + 1])!;
        const expected = [0, 1, 2].map((k) => srgb((colors[4 * v + k] as number) / max));
        [c.getX(i), c.getY(i), c.getZ(i)].forEach((value, k) =>
          expect(value, `vertex ${v} channel ${k}`).toBeCloseTo(expected[k]!, 4),
        );
      }
    }
  });

  it('three.js JSON: the color attribute of BufferGeometry.toJSON()', async () => {
    const source = new THREE.BufferGeometry();
    source.setAttribute('position', new THREE.Float32BufferAttribute(SOUP_POSITIONS, 3));
    source.setAttribute('color', new THREE.Float32BufferAttribute(SOUP_COLORS, 3));
    const geometry = await loadMesh(textBytes(JSON.stringify(source.toJSON())));
    expect(cornerColors(geometry)).toEqual(expectedCornerColors(SOUP_POSITIONS, SOUP_COLORS, null));
  });
});

describe("a user's BufferGeometry", () => {
  it('plain float RGB is shared, never copied or changed', () => {
    const source = new THREE.BufferGeometry();
    source.setAttribute('position', new THREE.Float32BufferAttribute([0, 0, 0, 1, 0, 0, 0, 1, 0], 3));
    source.setAttribute('normal', new THREE.Float32BufferAttribute([0, 0, 1, 0, 0, 1, 0, 0, 1], 3));
    const color = new THREE.Float32BufferAttribute([1, 0, 0, 0, 1, 0, 0, 0, 1], 3);
    source.setAttribute('color', color);
    const geometry = fromBufferGeometry(source);
    expect(geometry.getAttribute('color')).toBe(color);
    expect(Array.from(color.array)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });

  it('normalized RGBA bytes become float RGB; without normals too (computed, welded)', () => {
    for (const withNormals of [true, false]) {
      const source = new THREE.BufferGeometry();
      source.setAttribute('position', new THREE.Float32BufferAttribute(SOUP_POSITIONS, 3));
      if (withNormals)
        source.setAttribute(
          'normal',
          new THREE.Float32BufferAttribute(
            Array.from({ length: 18 }, (_, i) => (i % 3 === 2 ? 1 : 0)),
            3,
          ),
        );
      const bytes = Array.from({ length: 6 }, (_, v) => [
        ...SOUP_COLORS.slice(3 * v, 3 * v + 3).map((c) => Math.round(c * 255)),
        255,
      ]).flat();
      source.setAttribute('color', new THREE.Uint8BufferAttribute(bytes, 4, true));
      const geometry = fromBufferGeometry(source);
      expectFloatRgb(geometry);
      const expected = SOUP_COLORS.map((c) => Math.round(c * 255) / 255);
      expect(cornerColors(geometry), `normals ${withNormals}`).toEqual(
        expectedCornerColors(SOUP_POSITIONS, expected, null),
      );
      expect((source.getAttribute('color') as THREE.BufferAttribute).array).toBeInstanceOf(Uint8Array);
    }
  });

  it('a color attribute of the wrong size is MESH_LENGTH', () => {
    const source = new THREE.BufferGeometry();
    source.setAttribute('position', new THREE.Float32BufferAttribute([0, 0, 0, 1, 0, 0, 0, 1, 0], 3));
    source.setAttribute('color', new THREE.Float32BufferAttribute([1, 0, 0, 0, 1, 0], 2));
    expect(() => fromBufferGeometry(source)).toThrow(
      /"color" attribute has 3 items of size 2; it needs 3 of size 3 \(RGB\) or 4 \(RGBA\)/,
    );
  });
});

describe('the color-triangle primitive', () => {
  it('is one triangle facing +z on the unit circle, red at the top, green at the bottom left, blue at the bottom right', async () => {
    const geometry = await loadMesh('color-triangle');
    const s = Math.sqrt(3) / 2;
    expect(cornerColors(geometry)).toEqual(
      expectedCornerColors([0, 1, 0, -s, -0.5, 0, s, -0.5, 0], [1, 0, 0, 0, 1, 0, 0, 0, 1], null),
    );
    const normal = geometry.getAttribute('normal');
    for (let i = 0; i < normal.count; i++) expect([normal.getX(i), normal.getY(i), normal.getZ(i)]).toEqual([0, 0, 1]);
  });
});
