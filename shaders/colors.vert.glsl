// Vertex colours (mode="colors"), vertex stage: each vertex's colour, passed on unlit for the rasteriser to blend.
// `color` is three's attribute (declared by three: the material has vertexColors), red, green and blue from 0 to 1.
// No lighting and no normals: the same picture in every viewport, whatever its shading model.

out vec3 vVertexColor;

void main() {
  vVertexColor = color;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
