// Phong shading, vertex stage: eye-space position and eye-space normal (through three's `normalMatrix`,
// the inverse transpose of the model-view matrix's upper 3x3) are passed on to be interpolated.

out vec3 vPositionEye;
out vec3 vNormalEye;

void main() {
  vec4 positionEye = modelViewMatrix * vec4(position, 1.0);
  vPositionEye = positionEye.xyz;
  vNormalEye = normalMatrix * normal;
  gl_Position = projectionMatrix * positionEye;
}
