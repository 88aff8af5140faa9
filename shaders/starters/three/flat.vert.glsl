// Flat shading, vertex stage, in three's names (three declares position, modelViewMatrix, projectionMatrix).
out vec3 vPosEye;

void main() {
  vec4 posEye = modelViewMatrix * vec4(position, 1.0);
  vPosEye = posEye.xyz;
  gl_Position = projectionMatrix * posEye;
}
