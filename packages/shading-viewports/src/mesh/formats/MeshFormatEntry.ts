import type * as THREE from 'three';
import type { BuildGeometryOptions } from '../build/buildGeometry';
import type { FormatInput } from './FormatInput';
import type { SniffedContent } from './SniffedContent';

/** One mesh format of the registry (meshFormats.ts): all that the loader, the props and the docs know of it. */
export interface MeshFormatEntry<Name extends string = string> {
  /** Its value of the `format` option and prop. */
  name: Name;
  /** File extensions (lower case, no dot) that announce it; none when only the keys of a .json file tell it. */
  extensions: readonly string[];
  /** The file names other files (a .gltf its .bin and images): among several files given, it is the mesh file. */
  namesOtherFiles?: boolean;
  /**
   * Tests of the content that recognise it when neither the `format` option nor the extension says, each with its
   * place among all the formats' tests (sniffFormat tries the lowest first).
   */
  sniffs: readonly { order: number; test: (content: SniffedContent) => boolean }[];
  /** Reads the file into the geometry loadMesh promises; its parser module is imported on first use. */
  parse: (input: FormatInput, options: BuildGeometryOptions) => Promise<THREE.BufferGeometry>;
  /** Its row of the table "File formats" in docs/meshes.md (formats that share a row give the same one). */
  docs: { format: string; readBy: string; notes: string };
}
