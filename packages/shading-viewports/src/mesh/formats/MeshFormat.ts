/** The file formats loadMesh reads. */
export type MeshFormat = 'course-json' | 'obj' | 'stl' | 'ply' | 'gltf' | 'glb' | 'three-json';
