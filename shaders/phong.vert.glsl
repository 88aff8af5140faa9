// Phong shading, vertex stage: eye-space position and eye-space normal (through the normal matrix, see
// normal.glsl) are passed on to be interpolated.

#include "normal.glsl"
#include "point.glsl"

out vec3 vPositionEye;
out vec3 vNormalEye;

void main() {
  vec4 positionEye = modelViewMatrix * vec4(position, 1.0);
  vPositionEye = positionEye.xyz;
  vNormalEye = normalToEye(normal);
  gl_PointSize = uPointSize;
  gl_Position = projectionMatrix * positionEye;
}
