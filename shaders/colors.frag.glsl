// Vertex colours (mode="colors"), fragment stage: the three corners' colours blended by the pixel's barycentric
// coordinates, which the rasteriser computes perspective-correct (the default `smooth` interpolation), as written.
// The canvas shows these numbers as they are (no output conversion), so a corner of (1, 0, 0) is the byte 255.

in vec3 vVertexColor;
out vec4 fragColor;

void main() {
  fragColor = vec4(vVertexColor, 1.0);
}
