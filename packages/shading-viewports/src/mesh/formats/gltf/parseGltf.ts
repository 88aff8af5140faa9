import * as THREE from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { MeshError } from '../../MeshError';
import { buildGeometry, type BuildGeometryOptions } from '../../build/buildGeometry';
import { checkTriangleCount } from '../../build/checkTriangleCount';
import { mergeSceneMeshes } from '../mergeSceneMeshes';
import { rawMeshFromGeometry } from '../../build/rawMeshFromGeometry';
import { CHUNK_BIN, CHUNK_JSON, GLB_MAGIC, MESHOPT, externalBuffers, makeGlb, packBuffers } from './gltfBuffers';
import type { FileContext } from '../FileContext';
import { field, list } from '../jsonFields';

const DRACO = 'KHR_draco_mesh_compression';

/**
 * Reads glTF 2.0 (.gltf JSON or .glb) with three's GLTFLoader.parse, with no DOM needed: materials, textures and
 * images are removed from the JSON first (only geometry is used, and image decoding needs a browser). Triangles
 * are counted from the accessors before the loader runs. All meshes of the default scene are merged with their
 * world transforms. Draco- and meshopt-compressed files load their decoder on first use (gltfDecoders.ts).
 * External buffers come from `context.resolveFile` (files given together) or resolve against `path` (a URL's
 * folder); a file or bytes without either cannot reach them, and say so. `COLOR_0` (floats or normalized integers,
 * RGB or RGBA) becomes the `color` attribute, alpha dropped, encoded from glTF's linear values to sRGB (see
 * srgbColors).
 */
export async function parseGltf(
  bytes: ArrayBuffer,
  path: string,
  options: BuildGeometryOptions = {},
  context: FileContext = {},
): Promise<THREE.BufferGeometry> {
  const view = new DataView(bytes);
  const isGlb = bytes.byteLength >= 4 && view.getUint32(0, true) === GLB_MAGIC;
  const label = isGlb ? 'The GLB file' : 'The glTF file';
  let json: Record<string, unknown>;
  let bin: Uint8Array | null = null;
  if (isGlb) {
    if (bytes.byteLength < 20)
      throw new MeshError(
        'MESH_PARSE',
        `${label} is truncated: ${bytes.byteLength} bytes is shorter than a GLB header.`,
      );
    const version = view.getUint32(4, true);
    const length = view.getUint32(8, true);
    if (version !== 2)
      throw new MeshError('MESH_PARSE', `${label} is GLB version ${version}; only glTF 2.0 is supported.`);
    if (length > bytes.byteLength)
      throw new MeshError(
        'MESH_PARSE',
        `${label} is truncated: its header says ${length} bytes but it has ${bytes.byteLength}.`,
      );
    const jsonLength = view.getUint32(12, true);
    if (view.getUint32(16, true) !== CHUNK_JSON || 20 + jsonLength > length) {
      throw new MeshError('MESH_PARSE', `${label} is damaged: its first chunk is not a complete JSON chunk.`);
    }
    json = parseJsonObject(new Uint8Array(bytes, 20, jsonLength), label);
    const binStart = 20 + jsonLength + ((4 - (jsonLength % 4)) % 4);
    if (binStart + 8 <= length) {
      const binLength = view.getUint32(binStart, true);
      if (view.getUint32(binStart + 4, true) === CHUNK_BIN) {
        if (binStart + 8 + binLength > length)
          throw new MeshError('MESH_PARSE', `${label} is truncated: its binary chunk is cut short.`);
        bin = new Uint8Array(bytes, binStart + 8, binLength);
      }
    }
  } else {
    json = parseJsonObject(new Uint8Array(bytes), label);
  }
  const asset = field(json, 'asset');
  const version = field(asset, 'version');
  if (typeof version !== 'string' || !version.startsWith('2')) {
    throw new MeshError(
      'MESH_PARSE',
      `${label} has asset.version ${JSON.stringify(version)}; only glTF 2.0 is supported.`,
    );
  }
  if (list(field(json, 'meshes')).length === 0)
    throw new MeshError(
      'MESH_EMPTY',
      `${label} has no meshes (it may hold only a scene graph, cameras or animations).`,
    );
  checkTriangleCount(countTriangles(json), options.maxTriangles, label);

  const cleaned = withoutMaterials(json);
  const named = context.name ? `${label} "${context.name}"` : label;
  // Embedded buffers (the GLB chunk, data: URIs) and the files given with this one become one GLB chunk, so the
  // loader never fetches anything for them.
  const external = await externalBuffers(cleaned, path, named, context);
  const packed = packBuffers(cleaned, isGlb ? bin : null, label, external);
  const input: string | ArrayBuffer = packed
    ? makeGlb(JSON.stringify(packed.json), packed.bin)
    : isGlb
      ? makeGlb(JSON.stringify(cleaned), bin)
      : JSON.stringify(cleaned);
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
    if (used.some((name) => MESHOPT.includes(name as string)))
      loader.setMeshoptDecoder(await decoders.meshoptDecoder(label));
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
    const raw = rawMeshFromGeometry(merged, label);
    if (raw.colors) raw.colors = srgbColors(raw.colors);
    return buildGeometry(raw, options);
  } finally {
    merged.dispose();
  }
}

/**
 * glTF's vertex colours are linear; the canvases show the numbers they are given as sRGB (no output conversion), so
 * each vertex's colour is encoded to sRGB here, as a glTF viewer's output stage encodes it: a vertex shows the colour
 * its author saw. Between vertices the blend is of the encoded values (the slides' interpolation), which differs a
 * little from a viewer that blends linear values. Written in place: the array is the merged geometry's, ours to drop.
 */
function srgbColors(colors: Float32Array): Float32Array {
  const color = new THREE.Color();
  for (let i = 0; i < colors.length; i += 3) {
    // Set directly, not through setRGB, which would convert by the page's colour management.
    color.r = colors[i] as number;
    color.g = colors[i + 1] as number;
    color.b = colors[i + 2] as number;
    color.convertLinearToSRGB();
    colors[i] = color.r;
    colors[i + 1] = color.g;
    colors[i + 2] = color.b;
  }
  return colors;
}

function parseJsonObject(bytes: Uint8Array, label: string): Record<string, unknown> {
  let value: unknown;
  try {
    value = JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(bytes));
  } catch (error) {
    throw new MeshError(
      'MESH_PARSE',
      `${label} does not contain valid JSON: ${error instanceof Error ? error.message : String(error)}.`,
      { cause: error },
    );
  }
  if (typeof value !== 'object' || value === null || Array.isArray(value))
    throw new MeshError('MESH_PARSE', `${label}'s JSON is not an object.`);
  return value as Record<string, unknown>;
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
