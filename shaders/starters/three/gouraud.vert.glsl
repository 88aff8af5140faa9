// Gouraud shading, vertex stage, in three's names (position, normal, modelViewMatrix, normalMatrix, viewMatrix,
// projectionMatrix come from three): the Phong lighting model per vertex.
uniform vec3 uLightPosition;   // world space
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uDiffuse;
uniform vec3 uSpecular;
uniform float uShininess;

out vec3 vColor;

void main() {
  vec4 posEye = modelViewMatrix * vec4(position, 1.0);
  vec3 N = normalize(normalMatrix * normal);
  // TODO: L, V and R = normalize(-reflect(L, N)) at this vertex, then
  // ambient + diffuse + specular.
  vColor = uAmbient;
  gl_Position = projectionMatrix * posEye;
}
