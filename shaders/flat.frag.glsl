// Flat shading, fragment stage: one normal per triangle, computed in eye space from the derivatives of the
// interpolated position. Across a triangle posEye is linear, so dFdx and dFdy are two vectors in its plane and
// their cross product is the face normal (pointing to the viewer, since screen x and y are right-handed with +z).
// NO_FACES (points and lines mode): the primitive's one normal instead, lit per fragment all the same.
// DEBUG_NORMALS (a debug view): that normal as a colour, N * 0.5 + 0.5, instead of the lighting.

#include "lighting.glsl"
#include "light.glsl"

in vec3 vPositionEye;
flat in vec3 vPrimitiveNormalEye;
out vec4 fragColor;

void main() {
#ifdef NO_FACES
  vec3 N = normalize(vPrimitiveNormalEye);
#else
  vec3 N = normalize(cross(dFdx(vPositionEye), dFdy(vPositionEye)));
#endif
#ifdef DEBUG_NORMALS
  fragColor = vec4(N * 0.5 + 0.5, 1.0);
#else
  fragColor = vec4(phongLighting(N, vPositionEye, lightPositionEye()), 1.0);
#endif
}
