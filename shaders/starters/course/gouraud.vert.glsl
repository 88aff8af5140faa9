#version 300 es
// Gouraud shading, vertex stage: the Phong lighting model per vertex, in eye space; the colour is interpolated.
in vec3 aPosition;
in vec3 aNormal;

uniform mat4 uMMatrix;
uniform mat4 uVMatrix;
uniform mat4 uPMatrix;
uniform mat4 uNormalMatrix;   // (M⁻¹)ᵀ of the model-view matrix M, its 3 × 3 part
uniform vec3 uLightPos;       // world space
uniform vec3 uLightColor;
uniform vec3 uKa;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

out vec3 vColor;

void main() {
  vec4 posEye = uVMatrix * uMMatrix * vec4(aPosition, 1.0);
  vec3 N = normalize(mat3(uNormalMatrix) * aNormal);
  // TODO: L, V and R = normalize(-reflect(L, N)) at this vertex, then
  // ambient + diffuse + specular.
  vColor = uKa;
  gl_Position = uPMatrix * posEye;
}
