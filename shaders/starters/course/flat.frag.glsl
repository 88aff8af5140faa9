#version 300 es
precision highp float;
// Flat shading, fragment stage: one normal per triangle, N = normalize(cross(dFdx(vPosEye), dFdy(vPosEye))),
// then the Phong lighting model (ambient + diffuse + specular) in eye space.
in vec3 vPosEye;

uniform mat4 uVMatrix;
uniform vec3 uLightPos;   // world space: bring it to eye space with uVMatrix
uniform vec3 uLightColor;
uniform vec3 uKa;
uniform vec3 uKd;
uniform vec3 uKs;
uniform float uShininess;

out vec4 fragColor;

void main() {
  // TODO: the face normal N, L, V and R = normalize(-reflect(L, N)),
  // then the three terms.
  vec3 color = uKa;
  fragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
}
