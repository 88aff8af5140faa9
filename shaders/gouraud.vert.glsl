// Gouraud shading, vertex stage: the lighting equation evaluated once per vertex, in eye space.
// Normals go through the normal matrix (see normal.glsl), which keeps them perpendicular to the surface under
// non-uniform scaling.
// DEBUG_NORMALS (a debug view): the vertex normal as a colour, N * 0.5 + 0.5, instead of the lighting; the rasteriser
// interpolates it like any Gouraud colour, so the picture shows the interpolated (not re-normalised) normal.

#include "lighting.glsl"
#include "light.glsl"
#include "normal.glsl"
#include "point.glsl"

out vec3 vColor;

void main() {
  vec4 positionEye = modelViewMatrix * vec4(position, 1.0);
  vec3 N = normalize(normalToEye(normal));
#ifdef DEBUG_NORMALS
  vColor = N * 0.5 + 0.5;
#else
  vColor = phongLighting(N, positionEye.xyz, lightPositionEye());
#endif
  gl_PointSize = uPointSize;
  gl_Position = projectionMatrix * positionEye;
}
