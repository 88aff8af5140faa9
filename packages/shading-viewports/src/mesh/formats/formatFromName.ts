import type { MeshFormat } from './MeshFormat';

/**
 * The format a URL or file name announces by its extension (query and hash ignored): a MeshFormat, 'json' when
 * the content must tell course JSON from three's JSON, or undefined for no or an unknown extension.
 */
export function formatFromName(name: string): MeshFormat | 'json' | undefined {
  const path = name.split(/[?#]/, 1)[0] ?? '';
  const match = /\.([A-Za-z0-9]+)$/.exec(path);
  switch (match?.[1]?.toLowerCase()) {
    case 'obj':
      return 'obj';
    case 'stl':
      return 'stl';
    case 'ply':
      return 'ply';
    case 'gltf':
      return 'gltf';
    case 'glb':
      return 'glb';
    case 'json':
      return 'json';
    default:
      return undefined;
  }
}
