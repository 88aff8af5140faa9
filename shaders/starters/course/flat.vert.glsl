#version 300 es
// Flat shading, vertex stage. Bring the vertex into eye space: the fragment stage takes the face normal from the
// derivatives of this position, so no normal is passed on.
in vec3 aPosition;

uniform mat4 uMMatrix;
uniform mat4 uVMatrix;
uniform mat4 uPMatrix;

out vec3 vPosEye;

void main() {
  vec4 posEye = uVMatrix * uMMatrix * vec4(aPosition, 1.0);
  vPosEye = posEye.xyz;
  gl_Position = uPMatrix * posEye;
}
