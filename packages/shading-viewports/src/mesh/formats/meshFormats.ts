import type * as THREE from 'three';
import type { BuildGeometryOptions } from '../build/buildGeometry';
import type { MeshFormatEntry } from './MeshFormatEntry';
import type { FormatInput } from './FormatInput';
import type { SniffedContent } from './SniffedContent';
import { decodeText } from './readJson';

// The registry of mesh formats. Every list of formats is read from it: the MeshFormat type, extensions, content
// sniffing, the parser of each, the files given together, the `format` option's check, and the docs (a unit test
// compares the docs rows with docs/meshes.md and the names with the README's `format` row). The order is the one
// the `format` option's message lists. A parser is imported on first use, so no app downloads one it never needs.

const GLTF_DOCS = {
  format: 'glTF 2.0 / GLB',
  readBy: "three's `GLTFLoader`",
  notes:
    'all meshes of the default scene merged with their world transforms; materials, textures and images are not read (only geometry is used); Draco and meshopt compression, `KHR_mesh_quantization`, interleaved buffers, triangle strips and fans. glTF 1.0 is refused with a sentence',
};

/** Every mesh format loadMesh reads, one entry each (see MeshFormatEntry). */
export const MESH_FORMATS = [
  {
    name: 'course-json',
    extensions: [],
    sniffs: [],
    parse: async (input, options) =>
      (await import('./courseJson/parseCourseMesh')).parseCourseMesh(input.json(), options),
    docs: {
      format: 'course JSON',
      readBy:
        'our validator (`parseCourseMesh.ts`); files of 1 MB or more by a byte reader in a worker (`readCourseJsonBytes.ts`)',
      notes: 'see [Course JSON](#course-json)',
    },
  },
  {
    name: 'obj',
    extensions: ['obj'],
    // "v" lines, in text without control characters.
    sniffs: [
      {
        order: 60,
        test: (content) =>
          // eslint-disable-next-line no-control-regex -- control characters are what tells a binary file from text
          /^[ \t]*v[ \t]+[-+.\d]/m.test(content.text()) && !/[\u0000-\u0008\u000e-\u001f]/.test(content.text()),
      },
    ],
    parse: async (input, options) =>
      (await import('./obj/parseObj')).parseObj(decodeText(new Uint8Array(input.bytes), 'OBJ', input.where), options),
    docs: {
      format: 'OBJ',
      readBy: "three's `OBJLoader`",
      notes: 'polygons triangulated, negative indices, `vt`/`vn`, vertex colours `v x y z r g b`',
    },
  },
  {
    name: 'stl',
    extensions: ['stl'],
    // A binary STL's exact size (84 + 50 × n bytes) is tried before the text tests: binary headers often start with "solid".
    sniffs: [
      { order: 20, test: isBinaryStl },
      { order: 50, test: (content) => /^solid(\s|$)/.test(content.head) },
    ],
    parse: async (input, options) => (await import('./stl/parseStl')).parseStl(input.bytes, options),
    docs: {
      format: 'STL',
      readBy: "three's `STLLoader`",
      notes:
        'ASCII and binary (a binary file whose header starts with `solid` too); facet normals are ignored (per face, not per vertex), normals are computed',
    },
  },
  {
    name: 'ply',
    extensions: ['ply'],
    sniffs: [{ order: 30, test: (content) => /^ply\s/.test(content.head) }],
    parse: async (input, options) => (await import('./ply/parsePly')).parsePly(input.bytes, options),
    docs: {
      format: 'PLY',
      readBy: "three's `PLYLoader` for the vertices, our reader for the faces (`parsePly.ts`)",
      notes: 'ASCII, binary little- and big-endian; see [PLY](#ply)',
    },
  },
  { name: 'gltf', extensions: ['gltf'], namesOtherFiles: true, sniffs: [], parse: readGltf, docs: GLTF_DOCS },
  {
    name: 'glb',
    extensions: ['glb'],
    namesOtherFiles: true,
    // The magic "glTF" comes first of all tests.
    sniffs: [
      {
        order: 10,
        test: ({ bytes }) =>
          bytes.length >= 12 && bytes[0] === 0x67 && bytes[1] === 0x6c && bytes[2] === 0x54 && bytes[3] === 0x46,
      },
    ],
    parse: readGltf,
    docs: GLTF_DOCS,
  },
  {
    name: 'three-json',
    extensions: [],
    sniffs: [],
    parse: async (input, options) => (await import('./threeJson/parseThreeJson')).parseThreeJson(input.json(), options),
    docs: {
      format: 'three.js JSON',
      readBy: "three's `BufferGeometryLoader`",
      notes: '`BufferGeometry.toJSON()` output',
    },
  },
] as const satisfies readonly MeshFormatEntry[];

function isBinaryStl({ bytes }: SniffedContent): boolean {
  return (
    bytes.length >= 84 &&
    84 + 50 * new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength).getUint32(80, true) === bytes.length
  );
}

/** .gltf and .glb: one parser, whose external buffers resolve against the URL's folder, as GLTFLoader.load would. */
async function readGltf(input: FormatInput, options: BuildGeometryOptions): Promise<THREE.BufferGeometry> {
  const name = input.context.name ?? '';
  const path =
    /^[a-z][a-z0-9+.-]*:|\//i.test(name) && !name.startsWith('data:') && !input.context.resolveFile
      ? name.slice(0, name.lastIndexOf('/') + 1)
      : '';
  const { parseGltf } = await import('./gltf/parseGltf');
  return parseGltf(input.bytes, path, options, input.context);
}
