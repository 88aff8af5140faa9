// Flat shading, vertex stage: only the eye-space position is passed on.
// The face normal is not an attribute: the fragment stage recovers it from screen-space derivatives, so the
// mesh needs no per-face vertex copies and any indexed mesh (shared vertices) is shaded per face.

out vec3 vPositionEye;

void main() {
  vec4 positionEye = modelViewMatrix * vec4(position, 1.0);
  vPositionEye = positionEye.xyz;
  gl_Position = projectionMatrix * positionEye;
}
