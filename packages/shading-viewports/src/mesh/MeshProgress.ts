/** How far a mesh load has come: 'download' counts bytes (total from content-length when known), then 'parse' goes 0 → total. */
export interface MeshProgress {
  phase: 'download' | 'parse';
  loaded: number;
  total?: number;
}
