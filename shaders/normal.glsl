// A model-space normal brought into eye space. The right matrix is three's `normalMatrix`, the inverse transpose
// of the model-view matrix's upper 3x3 (M = R2 S R1 gives (M^-1)^T = R2 S^-1 R1: rotations kept, scales inverted).
// NAIVE_NORMAL_MATRIX uses M itself, the mistake the course warns about: under non-uniform scaling it tilts normals
// off the surface. Uses three's built-in `normalMatrix` and `modelViewMatrix`.

vec3 normalToEye(vec3 objectNormal) {
#ifdef NAIVE_NORMAL_MATRIX
  return mat3(modelViewMatrix) * objectNormal;
#else
  return normalMatrix * objectNormal;
#endif
}
