import type * as THREE from 'three';
import { MeshError } from '../MeshError';
import type { MeshFormat } from './MeshFormat';
import { buildGeometry, type BuildGeometryOptions } from '../build/buildGeometry';
import { OFF_THREAD_BYTES, readCourseJsonOffThread } from './courseJson/readCourseJsonOffThread';
import { formatFromName } from './formatFromName';
import { sniffFormat } from './sniffFormat';
import { parseCourseMesh } from './courseJson/parseCourseMesh';
import { readCourseJsonBytes } from './courseJson/readCourseJsonBytes';
import { decodeText, jsonKind, parseJson } from './readJson';
import { parseThreeJson } from './threeJson/parseThreeJson';

/** Where the bytes came from and what the caller said they are. */
export interface ParseMeshBytesContext {
  /** The `format` option: wins over the name and the content. */
  format?: MeshFormat;
  /** URL or file name, for the extension and for messages. */
  name?: string;
  /** Cancels a parse running in the worker. */
  signal?: AbortSignal;
  /** The `dracoPath` option: where the Draco decoder's files are. */
  dracoPath?: string;
  /** The other files given with this one (a .gltf's .bin and images): the bytes of one by its relative URI. */
  resolveFile?: (uri: string) => Promise<ArrayBuffer | undefined>;
  /** Names of the other files given, for messages. */
  fileNames?: readonly string[];
}

/**
 * Parses the bytes of a mesh file into a geometry. The format is the `format` option, else the name's extension,
 * else sniffed from the content; JSON is told apart by its keys. Throws (or rejects with) MeshError.
 */
export async function parseMeshBytes(bytes: ArrayBuffer, context: ParseMeshBytesContext, options: BuildGeometryOptions): Promise<THREE.BufferGeometry> {
  const view = new Uint8Array(bytes);
  const where = context.name ? ` "${context.name}"` : '';
  if (view.length === 0) throw new MeshError('MESH_EMPTY', `The mesh file${where} is empty (0 bytes).`);
  let format: MeshFormat | 'json' | undefined = context.format ?? (context.name ? formatFromName(context.name) : undefined);
  if (format === undefined) format = sniffFormat(view);
  if (format === undefined) {
    throw new MeshError(
      'MESH_FORMAT',
      `The format of the mesh file${where} is not recognised; use a .obj, .stl, .ply, .gltf, .glb or .json file, or pass the \`format\` option.`,
    );
  }
  if ((format === 'json' || format === 'course-json') && bytes.byteLength >= OFF_THREAD_BYTES) {
    // A big course-JSON file is parsed and validated in a worker; the main thread only wraps the arrays.
    const result = await readCourseJsonOffThread(
      { bytes, where, format, ...(options.maxTriangles !== undefined ? { maxTriangles: options.maxTriangles } : {}) },
      context.signal,
    );
    if ('raw' in result) return buildGeometry(result.raw, options);
    return parseOnThisThread(result.bytes, format, context, where, options);
  }
  return parseOnThisThread(bytes, format, context, where, options);
}

async function parseOnThisThread(
  bytes: ArrayBuffer,
  detected: MeshFormat | 'json',
  context: ParseMeshBytesContext,
  where: string,
  options: BuildGeometryOptions,
): Promise<THREE.BufferGeometry> {
  const view = new Uint8Array(bytes);
  let format = detected;
  if ((format === 'json' || format === 'course-json') && bytes.byteLength >= OFF_THREAD_BYTES) {
    // A big file that could not go to the worker: the same byte reader the worker uses, else the general path below.
    const raw = readCourseJsonBytes(view, options.maxTriangles !== undefined ? { maxTriangles: options.maxTriangles } : {});
    if (raw) return buildGeometry(raw, options);
  }
  if (format === 'json' || format === 'course-json' || format === 'three-json') {
    const json = parseJson(view, where);
    const kind = format === 'json' ? jsonKind(json) : format;
    if (kind === undefined) {
      throw new MeshError(
        'MESH_FORMAT',
        `The JSON file${where} is not a mesh this loader knows: expected course JSON ("vertexPositions", …), three.js geometry JSON ("type": "BufferGeometry") or glTF ("asset").`,
      );
    }
    if (kind === 'course-json') return parseCourseMesh(json, options);
    if (kind === 'three-json') return parseThreeJson(json, options);
    format = kind;
  }
  switch (format) {
    // three's loaders are imported on first use, so they stay out of the bundle of apps that never need them.
    case 'obj': {
      const { parseObj } = await import('./obj/parseObj');
      return parseObj(decodeText(view, 'OBJ', where), options);
    }
    case 'stl': {
      const { parseStl } = await import('./stl/parseStl');
      return parseStl(bytes, options);
    }
    case 'ply': {
      const { parsePly } = await import('./ply/parsePly');
      return parsePly(bytes, options);
    }
    case 'gltf':
    case 'glb': {
      // External buffers resolve against the URL's folder, as GLTFLoader.load would.
      const name = context.name ?? '';
      const path = /^[a-z][a-z0-9+.-]*:|\//i.test(name) && !name.startsWith('data:') && !context.resolveFile ? name.slice(0, name.lastIndexOf('/') + 1) : '';
      const { parseGltf } = await import('./gltf/parseGltf');
      return parseGltf(bytes, path, options, context);
    }
  }
}
