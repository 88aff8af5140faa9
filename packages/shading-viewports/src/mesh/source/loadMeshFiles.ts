import type * as THREE from 'three';
import { MeshError } from '../MeshError';
import type { BuildGeometryOptions } from '../build/buildGeometry';
import { extensionList } from '../formats/extensionList';
import { JSON_STEP } from '../formats/jsonStep';
import type { MeshFormat } from '../formats/MeshFormat';
import type { MeshFormatEntry } from '../formats/MeshFormatEntry';
import { MESH_FORMATS } from '../formats/meshFormats';
import { parseMeshBytes, type ParseMeshBytesContext } from '../formats/parseMeshBytes';

const formats: readonly MeshFormatEntry<MeshFormat>[] = MESH_FORMATS;
/** Extensions of the formats whose file names the others (a .gltf its .bin and images): one of them is the mesh file. */
const NAMING = formats.filter((format) => format.namesOtherFiles).flatMap((format) => format.extensions);
/** Extensions of the files a mesh can be read from, the naming ones first; the others given with one (.bin, images, .mtl) are its resources. */
const MESH_EXTENSIONS = [
  ...NAMING,
  ...formats.filter((format) => !format.namesOtherFiles).flatMap((format) => format.extensions),
  ...JSON_STEP.extensions,
];
const MESH_FILE = endsWithOneOf(MESH_EXTENSIONS);
const NAMING_FILE = endsWithOneOf(NAMING);

/**
 * Several files given as one mesh (`File[]`, a `FileList` from a picker or a drop): the one mesh file among them
 * (one with a format's extension, or .json) is read, and the glTF buffers it names are taken from the others, matched
 * by their path relative to it (a folder pick's `webkitRelativePath`), else by file name. Images are not read:
 * only geometry is used. Rejects with MESH_FORMAT when the list holds no mesh file, several, or something that is
 * not a file, and MESH_FETCH when a buffer the glTF names is missing.
 */
export async function loadMeshFiles(
  list: ArrayLike<unknown>,
  context: ParseMeshBytesContext,
  build: BuildGeometryOptions,
  parsePhase: <T>(total: number, run: () => T | Promise<T>) => Promise<T>,
  onProgress?: (p: { phase: 'download'; loaded: number; total?: number }) => void,
): Promise<THREE.BufferGeometry> {
  const files: { file: Blob; path: string }[] = [];
  for (let i = 0; i < list.length; i++) {
    const file = list[i];
    if (typeof Blob === 'undefined' || !(file instanceof Blob)) {
      throw new MeshError(
        'MESH_FORMAT',
        `mesh[${i}] is ${file === null ? 'null' : Array.isArray(file) ? 'an array' : `a ${typeof file}`}; an array given as the mesh must hold files (File objects: a .gltf with its .bin and images, say).`,
      );
    }
    files.push({ file, path: pathOf(file, i) });
  }
  if (files.length === 0)
    throw new MeshError('MESH_EMPTY', 'The mesh is an empty list of files; give at least the mesh file.');
  const names = files.map((f) => f.path);
  const candidates = context.format ? files : files.filter((f) => MESH_FILE.test(f.path));
  if (candidates.length === 0) {
    throw new MeshError(
      'MESH_FORMAT',
      `None of the files given (${quoted(names)}) is a mesh file; give a ${extensionList(MESH_EXTENSIONS)} among them.`,
    );
  }
  const main = pickMain(candidates, names);
  const bytes = await main.file.arrayBuffer();
  onProgress?.({ phase: 'download', loaded: bytes.byteLength, total: bytes.byteLength });
  const folder = main.path.slice(0, main.path.lastIndexOf('/') + 1);
  const resolveFile = async (uri: string): Promise<ArrayBuffer | undefined> => {
    const found = findFile(files, folder, uri);
    return found ? found.file.arrayBuffer() : undefined;
  };
  return parsePhase(bytes.byteLength, () =>
    parseMeshBytes(bytes, { ...context, name: main.path, resolveFile, fileNames: names }, build),
  );
}

/** The one mesh file: a single candidate, or the single .gltf / .glb (a naming format) when JSON files come with it; else MESH_FORMAT. */
function pickMain<T extends { path: string }>(candidates: T[], names: string[]): T {
  if (candidates.length === 1) return candidates[0] as T;
  const gltf = candidates.filter((f) => NAMING_FILE.test(f.path));
  if (gltf.length === 1) return gltf[0] as T;
  throw new MeshError(
    'MESH_FORMAT',
    `${candidates.length} mesh files were given (${quoted(candidates.map((c) => c.path))}, among ${quoted(names)}); give one mesh file, with the .bin and images a .gltf needs.`,
  );
}

/** The file a glTF URI names, relative to the glTF's folder; by file name alone when the paths do not say. */
function findFile<T extends { path: string }>(files: T[], folder: string, uri: string): T | undefined {
  let decoded = uri;
  try {
    decoded = decodeURIComponent(uri);
  } catch {
    // A URI with a stray % is matched as written.
  }
  const wanted = normalise(folder + decoded);
  const exact = files.find((f) => normalise(f.path) === wanted);
  if (exact) return exact;
  const base = wanted.slice(wanted.lastIndexOf('/') + 1);
  const byName = files.filter((f) => f.path.slice(f.path.lastIndexOf('/') + 1) === base);
  return byName.length === 1 ? byName[0] : undefined;
}

/** A relative path with "." and ".." segments resolved. */
function normalise(path: string): string {
  const out: string[] = [];
  for (const part of path.split('/')) {
    if (part === '' || part === '.') continue;
    if (part === '..') out.pop();
    else out.push(part);
  }
  return out.join('/');
}

/** The file's path inside a picked folder, else its name, else a placeholder. */
function pathOf(file: Blob, i: number): string {
  const named = file as Partial<File>;
  const relative = (named as { webkitRelativePath?: string }).webkitRelativePath;
  if (typeof relative === 'string' && relative !== '') return relative;
  return typeof named.name === 'string' && named.name !== '' ? named.name : `file ${i + 1}`;
}

/** A test for file names with one of the extensions (any case). */
function endsWithOneOf(extensions: readonly string[]): RegExp {
  return new RegExp(`\\.(${extensions.join('|')})$`, 'i');
}

function quoted(names: string[]): string {
  const shown = names.slice(0, 8).map((n) => `"${n}"`);
  return names.length > 8 ? `${shown.join(', ')} and ${names.length - 8} more` : shown.join(', ');
}
