// Flat shading, vertex stage: the eye-space position is passed on; the face normal is found per fragment.
// For triangles the face normal is not an attribute: the fragment stage recovers it from screen-space derivatives,
// so the mesh needs no per-face vertex copies. Points and lines have no face: they take one normal per primitive,
// the provoking vertex's (a `flat` varying is not interpolated).

#include "normal.glsl"
#include "point.glsl"

out vec3 vPositionEye;
flat out vec3 vPrimitiveNormalEye;

void main() {
  vec4 positionEye = modelViewMatrix * vec4(position, 1.0);
  vPositionEye = positionEye.xyz;
  vPrimitiveNormalEye = normalToEye(normal);
  gl_PointSize = uPointSize;
  gl_Position = projectionMatrix * positionEye;
}
