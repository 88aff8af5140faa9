// Flat shading, fragment stage: one normal per triangle, computed in eye space from the derivatives of the
// interpolated position. Across a triangle posEye is linear, so dFdx and dFdy are two vectors in its plane and
// their cross product is the face normal (pointing to the viewer, since screen x and y are right-handed with +z).

#include "lighting.glsl"
#include "light.glsl"

in vec3 vPositionEye;
out vec4 fragColor;

void main() {
  vec3 N = normalize(cross(dFdx(vPositionEye), dFdy(vPositionEye)));
  fragColor = vec4(phongLighting(N, vPositionEye, lightPositionEye()), 1.0);
}
