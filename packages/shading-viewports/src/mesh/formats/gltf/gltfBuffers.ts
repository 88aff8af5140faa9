import { MeshError } from '../../MeshError';
import type { FileContext } from '../FileContext';
import { field, list } from '../jsonFields';

// The buffers of a glTF: found among the files given with it, packed with the GLB's own into one binary chunk, written
// back as a GLB that three's loader reads in one go.

/** The GLB header's magic number ('glTF') and its chunk types. */
export const GLB_MAGIC = 0x46546c67;
export const CHUNK_JSON = 0x4e4f534a;
export const CHUNK_BIN = 0x004e4942;

/** The names of the meshopt compression extension. */
export const MESHOPT = ['EXT_meshopt_compression', 'KHR_meshopt_compression'];

/**
 * The bytes of each buffer the loader cannot reach by itself: by index, from the files given together with this
 * one. Empty when the buffers are embedded or resolve against a URL. Rejects with MESH_FETCH naming a missing file.
 */
export async function externalBuffers(
  json: Record<string, unknown>,
  path: string,
  label: string,
  context: FileContext,
): Promise<Map<number, Uint8Array>> {
  const found = new Map<number, Uint8Array>();
  const buffers = list(field(json, 'buffers'));
  for (let i = 0; i < buffers.length; i++) {
    const uri = field(buffers[i], 'uri');
    if (typeof uri !== 'string' || uri.startsWith('data:')) continue;
    if (context.resolveFile) {
      const bytes = await context.resolveFile(uri);
      if (!bytes) {
        const given = context.fileNames?.length ? ` (${context.fileNames.map((n) => `"${n}"`).join(', ')})` : '';
        throw new MeshError(
          'MESH_FETCH',
          `${label} needs "${uri}" for buffer ${i}, which is not among the files given${given}; give it too (pick or drop all the model's files, or its folder).`,
        );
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
export function meshoptOf(object: unknown): Record<string, unknown> | undefined {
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
export function packBuffers(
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
    throw new MeshError('MESH_PARSE', `${label}: buffer ${index} has a data: URI that cannot be decoded.`, {
      cause: error,
    });
  }
}

/** A GLB with the given JSON text and binary chunk. */
export function makeGlb(jsonText: string, bin: Uint8Array | null): ArrayBuffer {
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
