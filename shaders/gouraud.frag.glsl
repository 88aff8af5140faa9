// Gouraud shading, fragment stage: the colour computed at the vertices, interpolated across the triangle by
// the rasteriser (perspective-correct barycentric weights); no lighting happens here.

in vec3 vColor;
out vec4 fragColor;

void main() {
  fragColor = vec4(vColor, 1.0);
}
