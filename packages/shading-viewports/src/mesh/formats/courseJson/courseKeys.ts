// The names course files give their mesh arrays; three-free, so the course-JSON worker's byte reader can use them.

/**
 * The keys a course mesh's arrays are read from, the documented name first, then the others found in public course
 * files and code (docs/meshes.md lists where). A file names each array once.
 */
export const COURSE_KEYS = {
  positions: ['vertexPositions'],
  normals: ['vertexNormals'],
  uvs: ['vertexTextureCoords', 'vertexTextureCoordinates', 'vertexTexCoords', 'texture_coords'],
  indices: ['indices', 'vertexIndices', 'triangleIndices'],
  colors: ['vertexColors'],
} as const;
