// The vertex stage of every example model: eye-space position and eye-space normal (three's normalMatrix, the
// inverse transpose), handed on to be interpolated, so that each example lights per fragment as Phong shading does.
// Uses three's built-in `position`, `normal`, `modelViewMatrix`, `normalMatrix` and `projectionMatrix`.

out vec3 vPositionEye;
out vec3 vNormalEye;

void main() {
  vec4 positionEye = modelViewMatrix * vec4(position, 1.0);
  vPositionEye = positionEye.xyz;
  vNormalEye = normalMatrix * normal;
  gl_Position = projectionMatrix * positionEye;
}
