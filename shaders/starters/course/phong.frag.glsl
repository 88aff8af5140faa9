#version 300 es
precision highp float;
// Phong shading, fragment stage: the interpolated normal made unit length again, then the Phong lighting model
// (ambient + diffuse + specular) per fragment, in eye space.
in vec3 vPosEye;
in vec3 vNormalEye;

uniform mat4 uVMatrix;
uniform vec3 uLightPos;   // world space: bring it to eye space with uVMatrix
uniform vec3 uLightColor;
uniform vec3 uKa;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

out vec4 fragColor;

void main() {
  vec3 N = normalize(vNormalEye);
  // TODO: L, V = normalize(-vPosEye) and R = normalize(-reflect(L, N)),
  // then the three terms.
  vec3 color = uKa;
  fragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
}
