import * as THREE from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { MeshError } from './MeshError';
import { buildGeometry, type BuildGeometryOptions } from './buildGeometry';
import { checkTriangleCount } from './checkTriangleCount';
import { mergeSceneMeshes } from './mergeSceneMeshes';
import { rawMeshFromGeometry } from './rawMeshFromGeometry';

const GLB_MAGIC = 0x46546c67; // 'glTF'
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;

/** What parseGltf needs besides the bytes: the file's name, the files given with it, the Draco decoder's folder. */
export interface GltfContext {
  /** The URL or file name, for messages. */
  name?: string;
  /** The bytes of a file given with this one, by the relative URI the glTF uses. */
  resolveFile?: (uri: string) => Promise<ArrayBuffer | undefined>;
  /** The names of the files given, for messages. */
  fileNames?: readonly string[];
  /** Folder of the Draco decoder files; default: the copy shipped in dist/draco/. */
  dracoPath?: string;
}

const DRACO = 'KHR_draco_mesh_compression';
const MESHOPT = ['EXT_meshopt_compression', 'KHR_meshopt_compression'];

/**
 * Reads glTF 2.0 (.gltf JSON or .glb) with three's GLTFLoader.parse, with no DOM needed: materials, textures and
 * images are removed from the JSON first (only geometry is used, and image decoding needs a browser). Triangles
 * are counted from the accessors before the loader runs. All meshes of the default scene are merged with their
 * world transforms. Draco- and meshopt-compressed files load their decoder on first use (gltfDecoders.ts).
 * External buffers come from `context.resolveFile` (files given together) or resolve against `path` (a URL's
 * folder); a file or bytes without either cannot reach them, and say so.
 */
export async function parseGltf(bytes: ArrayBuffer, path: string, options: BuildGeometryOptions = {}, context: GltfContext = {}): Promise<THREE.BufferGeometry> {
  const view = new DataView(bytes);
  const isGlb = bytes.byteLength >= 4 && view.getUint32(0, true) === GLB_MAGIC;
  const label = isGlb ? 'The GLB file' : 'The glTF file';
  let json: Record<string, unknown>;
  let bin: Uint8Array | null = null;
  if (isGlb) {
    if (bytes.byteLength < 20) throw new MeshError('MESH_PARSE', `${label} is truncated: ${bytes.byteLength} bytes is shorter than a GLB header.`);
    const version = view.getUint32(4, true);
    const length = view.getUint32(8, true);
    if (version !== 2) throw new MeshError('MESH_PARSE', `${label} is GLB version ${version}; only glTF 2.0 is supported.`);
    if (length > bytes.byteLength) throw new MeshError('MESH_PARSE', `${label} is truncated: its header says ${length} bytes but it has ${bytes.byteLength}.`);
    const jsonLength = view.getUint32(12, true);
    if (view.getUint32(16, true) !== CHUNK_JSON || 20 + jsonLength > length) {
      throw new MeshError('MESH_PARSE', `${label} is damaged: its first chunk is not a complete JSON chunk.`);
    }
    json = parseJsonObject(new Uint8Array(bytes, 20, jsonLength), label);
    const binStart = 20 + jsonLength + ((4 - (jsonLength % 4)) % 4);
    if (binStart + 8 <= length) {
      const binLength = view.getUint32(binStart, true);
      if (view.getUint32(binStart + 4, true) === CHUNK_BIN) {
        if (binStart + 8 + binLength > length) throw new MeshError('MESH_PARSE', `${label} is truncated: its binary chunk is cut short.`);
        bin = new Uint8Array(bytes, binStart + 8, binLength);
      }
    }
  } else {
    json = parseJsonObject(new Uint8Array(bytes), label);
  }
  const asset = field(json, 'asset');
  const version = field(asset, 'version');
  if (typeof version !== 'string' || !version.startsWith('2')) {
    throw new MeshError('MESH_PARSE', `${label} has asset.version ${JSON.stringify(version)}; only glTF 2.0 is supported.`);
  }
  if (list(field(json, 'meshes')).length === 0) throw new MeshError('MESH_EMPTY', `${label} has no meshes (it may hold only a scene graph, cameras or animations).`);
  checkTriangleCount(countTriangles(json), options.maxTriangles, label);

  const cleaned = withoutMaterials(json);
  const named = context.name ? `${label} "${context.name}"` : label;
  // Embedded buffers (the GLB chunk, data: URIs) and the files given with this one become one GLB chunk, so the
  // loader never fetches anything for them.
  const external = await externalBuffers(cleaned, path, named, context);
  const packed = packBuffers(cleaned, isGlb ? bin : null, label, external);
  const input: string | ArrayBuffer = packed ? makeGlb(JSON.stringify(packed.json), packed.bin) : isGlb ? makeGlb(JSON.stringify(cleaned), bin) : JSON.stringify(cleaned);
  const loader = new GLTFLoader();
  const used = list(field(json, 'extensionsUsed'));
  let draco: { failed: { url: string } | null } | null = null;
  if (used.includes(DRACO) || used.some((name) => MESHOPT.includes(name as string))) {
    const decoders = await import('./gltfDecoders');
    if (used.includes(DRACO)) {
      const cached = await decoders.dracoLoader(label, context.dracoPath);
      loader.setDRACOLoader(cached.loader);
      draco = cached;
    }
    if (used.some((name) => MESHOPT.includes(name as string))) loader.setMeshoptDecoder(await decoders.meshoptDecoder(label));
  }
  const gltf = await new Promise<GLTF>((resolve, reject) => {
    try {
      loader.parse(input, path, resolve, (error: unknown) => reject(error));
    } catch (error) {
      reject(error);
    }
  }).catch(async (error: unknown) => {
    const message = error instanceof Error ? error.message : String(error);
    if (draco?.failed) {
      const { dracoDownloadError } = await import('./gltfDecoders');
      throw dracoDownloadError(label, context.dracoPath, draco.failed, message);
    }
    throw new MeshError('MESH_PARSE', `${label} could not be read: ${message}`, { cause: error });
  });

  let root: THREE.Object3D | undefined = gltf.scene ?? gltf.scenes?.[0];
  if (!root) {
    const meshes = (await gltf.parser.getDependencies('mesh')) as THREE.Object3D[];
    root = new THREE.Group();
    for (const mesh of meshes) root.add(mesh);
  }
  const merged = mergeSceneMeshes(root, label);
  root.traverse((object) => (object as THREE.Mesh).geometry?.dispose());
  if (!merged) throw new MeshError('MESH_EMPTY', `${label} has no triangle meshes in its scene.`);
  try {
    return buildGeometry(rawMeshFromGeometry(merged, label), options);
  } finally {
    merged.dispose();
  }
}

function parseJsonObject(bytes: Uint8Array, label: string): Record<string, unknown> {
  let value: unknown;
  try {
    value = JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(bytes));
  } catch (error) {
    throw new MeshError('MESH_PARSE', `${label} does not contain valid JSON: ${error instanceof Error ? error.message : String(error)}.`, { cause: error });
  }
  if (typeof value !== 'object' || value === null || Array.isArray(value)) throw new MeshError('MESH_PARSE', `${label}'s JSON is not an object.`);
  return value as Record<string, unknown>;
}

function field(object: unknown, key: string | number): unknown {
  if (typeof object !== 'object' || object === null) return undefined;
  return Object.prototype.hasOwnProperty.call(object, key) ? (object as Record<string, unknown>)[key] : undefined;
}

function list(value: unknown): unknown[] {
  return Array.isArray(value) ? value : [];
}

/** Triangles drawn by the nodes that reference meshes (or by every mesh once when no node does). */
function countTriangles(json: Record<string, unknown>): number {
  const accessors = list(field(json, 'accessors'));
  const meshes = list(field(json, 'meshes'));
  const perMesh = meshes.map((mesh) =>
    list(field(mesh, 'primitives')).reduce<number>((sum, primitive) => {
      const mode = field(primitive, 'mode') ?? 4;
      const indices = field(primitive, 'indices');
      const accessorIndex = typeof indices === 'number' ? indices : field(field(primitive, 'attributes'), 'POSITION');
      const count = typeof accessorIndex === 'number' ? field(accessors[accessorIndex], 'count') : 0;
      if (typeof count !== 'number' || !(count > 0)) return sum;
      if (mode === 4) return sum + Math.floor(count / 3);
      if (mode === 5 || mode === 6) return sum + Math.max(0, count - 2);
      return sum;
    }, 0),
  );
  const nodes = list(field(json, 'nodes'));
  const referencing = nodes.map((node) => field(node, 'mesh')).filter((m): m is number => typeof m === 'number');
  if (referencing.length === 0) return perMesh.reduce((a, b) => a + b, 0);
  return referencing.reduce((sum, m) => sum + (perMesh[m] ?? 0), 0);
}

const MATERIAL_EXTENSION = /^(KHR_materials_|KHR_texture_|EXT_texture_|MSFT_texture_)/;

/** A copy of the JSON without materials, textures, images and samplers (and the extensions that need them). */
function withoutMaterials(json: Record<string, unknown>): Record<string, unknown> {
  const cleaned: Record<string, unknown> = {};
  for (const key of Object.keys(json)) {
    if (key === 'materials' || key === 'textures' || key === 'images' || key === 'samplers') continue;
    cleaned[key] = json[key];
  }
  for (const key of ['extensionsUsed', 'extensionsRequired']) {
    const names = field(json, key);
    if (Array.isArray(names)) cleaned[key] = names.filter((n) => typeof n !== 'string' || !MATERIAL_EXTENSION.test(n));
  }
  const meshes = field(json, 'meshes');
  if (Array.isArray(meshes)) {
    cleaned.meshes = meshes.map((mesh) => {
      if (typeof mesh !== 'object' || mesh === null) return mesh;
      const primitives = field(mesh, 'primitives');
      return {
        ...(mesh as object),
        primitives: Array.isArray(primitives)
          ? primitives.map((p) => {
              if (typeof p !== 'object' || p === null) return p;
              const { material: _material, ...rest } = p as Record<string, unknown>;
              const extensions = field(p, 'extensions');
              if (typeof extensions === 'object' && extensions !== null) {
                const { KHR_materials_variants: _variants, ...others } = extensions as Record<string, unknown>;
                rest.extensions = others;
              }
              return rest;
            })
          : primitives,
      };
    });
  }
  return cleaned;
}

/**
 * The bytes of each buffer the loader cannot reach by itself: by index, from the files given together with this
 * one. Empty when the buffers are embedded or resolve against a URL. Rejects with MESH_FETCH naming a missing file.
 */
async function externalBuffers(json: Record<string, unknown>, path: string, label: string, context: GltfContext): Promise<Map<number, Uint8Array>> {
  const found = new Map<number, Uint8Array>();
  const buffers = list(field(json, 'buffers'));
  for (let i = 0; i < buffers.length; i++) {
    const uri = field(buffers[i], 'uri');
    if (typeof uri !== 'string' || uri.startsWith('data:')) continue;
    if (context.resolveFile) {
      const bytes = await context.resolveFile(uri);
      if (!bytes) {
        const given = context.fileNames?.length ? ` (${context.fileNames.map((n) => `"${n}"`).join(', ')})` : '';
        throw new MeshError('MESH_FETCH', `${label} needs "${uri}" for buffer ${i}, which is not among the files given${given}; give it too (pick or drop all the model's files, or its folder).`);
      }
      found.set(i, new Uint8Array(bytes));
    } else if (path === '') {
      throw new MeshError(
        'MESH_FETCH',
        `${label} keeps its data in "${uri}", a separate file, which a single file or bytes cannot reach; give the .gltf together with "${uri}" (several files, or the folder), or load it by its URL.`,
      );
    }
  }
  return found;
}

/** The meshopt extension object of a buffer view or buffer, if any. */
function meshoptOf(object: unknown): Record<string, unknown> | undefined {
  const extensions = field(object, 'extensions');
  for (const name of MESHOPT) {
    const ext = field(extensions, name);
    if (typeof ext === 'object' && ext !== null) return ext as Record<string, unknown>;
  }
  return undefined;
}

/**
 * When every buffer is embedded (buffer 0 of a GLB without uri is its binary chunk; others are data: URIs or files
 * given in `external`), one binary chunk holding them all, with the buffer views (and their meshopt extensions) moved
 * onto it. Meshopt fallback buffers (no data, only a size: the views that use them are decoded from another buffer)
 * stay buffers of their own. Null when a buffer is a file the loader must fetch from the URL's folder.
 */
function packBuffers(
  json: Record<string, unknown>,
  glbBin: Uint8Array | null,
  label: string,
  external: Map<number, Uint8Array>,
): { json: Record<string, unknown>; bin: Uint8Array } | null {
  const buffers = list(field(json, 'buffers'));
  if (buffers.length === 0) return null;
  const parts: Uint8Array[] = [];
  /** Old buffer index → new index (0: the packed chunk) and byte offset in it. */
  const moved: { buffer: number; offset: number }[] = [];
  const kept: unknown[] = [];
  let total = 0;
  for (let i = 0; i < buffers.length; i++) {
    const uri = field(buffers[i], 'uri');
    let part: Uint8Array | undefined;
    if (uri === undefined && i === 0 && glbBin) part = glbBin;
    else if (typeof uri === 'string' && uri.startsWith('data:')) part = decodeDataUri(uri, label, i);
    else part = external.get(i);
    if (!part) {
      if (uri === undefined && field(meshoptOf(buffers[i]), 'fallback') === true) {
        kept.push(buffers[i]);
        moved.push({ buffer: kept.length, offset: 0 });
        continue;
      }
      return null;
    }
    parts.push(part);
    moved.push({ buffer: 0, offset: total });
    total += part.length + ((4 - (part.length % 4)) % 4);
  }
  const bin = new Uint8Array(total);
  let at = 0;
  for (const part of parts) {
    bin.set(part, at);
    at += part.length + ((4 - (part.length % 4)) % 4);
  }
  const rebase = (object: Record<string, unknown>): Record<string, unknown> => {
    const buffer = field(object, 'buffer');
    const byteOffset = field(object, 'byteOffset') ?? 0;
    const to = typeof buffer === 'number' ? moved[buffer] : undefined;
    if (!to || typeof byteOffset !== 'number') return object;
    return { ...object, buffer: to.buffer, byteOffset: byteOffset + to.offset };
  };
  const bufferViews = list(field(json, 'bufferViews')).map((view) => {
    if (typeof view !== 'object' || view === null) return view;
    const rebased = rebase(view as Record<string, unknown>);
    const meshopt = meshoptOf(view);
    if (!meshopt) return rebased;
    const extensions = { ...(field(view, 'extensions') as Record<string, unknown>) };
    for (const name of MESHOPT) if (extensions[name]) extensions[name] = rebase(meshopt);
    return { ...rebased, extensions };
  });
  return { json: { ...json, buffers: [{ byteLength: total }, ...kept], bufferViews }, bin };
}

function decodeDataUri(uri: string, label: string, index: number): Uint8Array {
  const comma = uri.indexOf(',');
  const meta = comma === -1 ? '' : uri.slice(5, comma);
  const payload = comma === -1 ? '' : uri.slice(comma + 1);
  try {
    const text = /;base64$/i.test(meta) ? atob(payload) : decodeURIComponent(payload);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i) & 0xff;
    return bytes;
  } catch (error) {
    throw new MeshError('MESH_PARSE', `${label}: buffer ${index} has a data: URI that cannot be decoded.`, { cause: error });
  }
}

/** A GLB with the given JSON text and binary chunk. */
function makeGlb(jsonText: string, bin: Uint8Array | null): ArrayBuffer {
  const jsonBytes = new TextEncoder().encode(jsonText);
  const jsonPadded = jsonBytes.length + ((4 - (jsonBytes.length % 4)) % 4);
  const binPadded = bin ? bin.length + ((4 - (bin.length % 4)) % 4) : 0;
  const total = 12 + 8 + jsonPadded + (bin ? 8 + binPadded : 0);
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, GLB_MAGIC, true);
  view.setUint32(4, 2, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonPadded, true);
  view.setUint32(16, CHUNK_JSON, true);
  out.set(jsonBytes, 20);
  out.fill(0x20, 20 + jsonBytes.length, 20 + jsonPadded);
  if (bin) {
    const at = 20 + jsonPadded;
    view.setUint32(at, binPadded, true);
    view.setUint32(at + 4, CHUNK_BIN, true);
    out.set(bin, at + 8);
  }
  return out.buffer;
}
