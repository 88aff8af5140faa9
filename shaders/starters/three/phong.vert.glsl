// Phong shading, vertex stage, in three's names: eye-space position and normal, passed on to be interpolated.
out vec3 vPosEye;
out vec3 vNormalEye;

void main() {
  vec4 posEye = modelViewMatrix * vec4(position, 1.0);
  vPosEye = posEye.xyz;
  vNormalEye = normalMatrix * normal;
  gl_Position = projectionMatrix * posEye;
}
