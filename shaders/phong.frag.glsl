// Phong shading, fragment stage: the lighting equation per fragment, in eye space.
// The interpolated normal is re-normalised: a blend of unit vectors is shorter than one between vertices.

#include "lighting.glsl"
#include "light.glsl"

in vec3 vPositionEye;
in vec3 vNormalEye;
out vec4 fragColor;

void main() {
  vec3 N = normalize(vNormalEye);
  fragColor = vec4(phongLighting(N, vPositionEye, lightPositionEye()), 1.0);
}
