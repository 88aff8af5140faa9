// Gouraud shading, vertex stage: the lighting equation evaluated once per vertex, in eye space.
// Normals go through the normal matrix (see normal.glsl), which keeps them perpendicular to the surface under
// non-uniform scaling.

#include "lighting.glsl"
#include "light.glsl"
#include "normal.glsl"
#include "point.glsl"

out vec3 vColor;

void main() {
  vec4 positionEye = modelViewMatrix * vec4(position, 1.0);
  vec3 N = normalize(normalToEye(normal));
  vColor = phongLighting(N, positionEye.xyz, lightPositionEye());
  gl_PointSize = uPointSize;
  gl_Position = projectionMatrix * positionEye;
}
