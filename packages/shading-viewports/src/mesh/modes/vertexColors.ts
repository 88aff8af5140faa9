import type { BufferGeometry } from 'three';
import { MeshError } from '../MeshError';

// Small on purpose, like isPointCloud.ts: the component imports these without loading any parser.

/** Whether a geometry from loadMesh has vertex colours (the `color` attribute), which `mode="colors"` draws. */
export function hasVertexColors(geometry: BufferGeometry): boolean {
  return geometry.getAttribute('color') !== undefined;
}

/** The MESH_NO_COLORS error for a mesh without vertex colours that is to be drawn in colours mode. */
export function noColorsError(label: string): MeshError {
  return new MeshError(
    'MESH_NO_COLORS',
    `${label} has no vertex colours, which mode="colors" draws: add them (docs/meshes.md) or choose another mode.`,
  );
}
