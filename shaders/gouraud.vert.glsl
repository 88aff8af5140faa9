// Gouraud shading, vertex stage: the lighting equation evaluated once per vertex, in eye space.
// Normals go through three's `normalMatrix`, the inverse transpose of the model-view matrix's upper 3x3,
// which keeps them perpendicular to the surface under non-uniform scaling.

#include "lighting.glsl"
#include "light.glsl"

out vec3 vColor;

void main() {
  vec4 positionEye = modelViewMatrix * vec4(position, 1.0);
  vec3 N = normalize(normalMatrix * normal);
  vColor = phongLighting(N, positionEye.xyz, lightPositionEye());
  gl_Position = projectionMatrix * positionEye;
}
