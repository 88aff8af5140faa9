import { isPrimitiveName } from '../mesh/primitives/primitives';
import type { MeshSource } from '../mesh/MeshSource';

const MESH_FILE = /\.(json|obj|stl|ply|gltf|glb)$/i;

/** The file name at the end of a URL or path, without its query or fragment ("teapot.json"). */
function fileName(url: string): string {
  const path = url.split(/[?#]/)[0] ?? '';
  const last = path.split('/').filter(Boolean).pop() ?? '';
  try {
    return decodeURIComponent(last);
  } catch {
    return last;
  }
}

/**
 * How the viewports' names call the mesh: "the teapot" for a built-in one (its words: "the hollow cylinder"), the file
 * name for a URL or a file, a geometry's own name, else "the mesh".
 */
export function meshName(mesh: MeshSource | undefined): string {
  if (typeof mesh === 'string') {
    if (isPrimitiveName(mesh)) return `the ${mesh.replace(/-/g, ' ')}`;
    return fileName(mesh) || 'the mesh';
  }
  if (typeof File !== 'undefined' && mesh instanceof File) return mesh.name || 'the mesh';
  if (Array.isArray(mesh) || (typeof FileList !== 'undefined' && mesh instanceof FileList)) {
    const files = Array.from(mesh as ArrayLike<File>);
    return (files.find((file) => MESH_FILE.test(file.name)) ?? files[0])?.name || 'the mesh';
  }
  const named = mesh as { isBufferGeometry?: boolean; name?: unknown } | undefined;
  if (named?.isBufferGeometry && typeof named.name === 'string' && named.name) return named.name;
  return 'the mesh';
}
