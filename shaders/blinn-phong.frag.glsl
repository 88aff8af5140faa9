// Blinn-Phong shading, fragment stage: Phong shading (per fragment, the vertex stage of phong.vert.glsl) with the
// Blinn-Phong highlight, in eye space. The interpolated normal is re-normalised, as in phong.frag.glsl.
// DEBUG_NORMALS (a debug view): that re-normalised normal as a colour, N * 0.5 + 0.5, instead of the lighting.

#include "lighting.glsl"
#include "blinn-phong-lighting.glsl"
#include "light.glsl"

in vec3 vPositionEye;
in vec3 vNormalEye;
out vec4 fragColor;

void main() {
  vec3 N = normalize(vNormalEye);
#ifdef DEBUG_NORMALS
  fragColor = vec4(N * 0.5 + 0.5, 1.0);
#else
  fragColor = vec4(blinnPhongLighting(N, vPositionEye, lightPositionEye()), 1.0);
#endif
}
