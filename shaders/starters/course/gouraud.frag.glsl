#version 300 es
precision highp float;
// Gouraud shading, fragment stage: the rasteriser has interpolated the vertex colours; nothing is lit here.
in vec3 vColor;
out vec4 fragColor;

void main() {
  fragColor = vec4(vColor, 1.0);
}
