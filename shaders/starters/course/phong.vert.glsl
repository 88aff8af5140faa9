#version 300 es
// Phong shading, vertex stage: the eye-space position and normal are passed on to be interpolated.
in vec3 aPosition;
in vec3 aNormal;

uniform mat4 uMMatrix;
uniform mat4 uVMatrix;
uniform mat4 uPMatrix;
uniform mat4 uNormalMatrix;   // (M⁻¹)ᵀ of the model-view matrix M, its 3 × 3 part

out vec3 vPosEye;
out vec3 vNormalEye;

void main() {
  vec4 posEye = uVMatrix * uMMatrix * vec4(aPosition, 1.0);
  vPosEye = posEye.xyz;
  vNormalEye = mat3(uNormalMatrix) * aNormal;
  gl_Position = uPMatrix * posEye;
}
