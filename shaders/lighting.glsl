// The Phong lighting model of the course: ambient + diffuse + specular, for one point light, in eye space.
// Included by the flat, Gouraud and Phong shaders (our own includes are written with quotes), so the models can only
// differ in *where* it is evaluated (per face, per vertex, per fragment), never in the equation itself.
// Uses: uAmbient, uDiffuse, uSpecular, uShininess, uLightColor. Inputs are eye-space vectors.

uniform vec3 uAmbient;
uniform vec3 uDiffuse;
uniform vec3 uSpecular;
uniform float uShininess;
uniform vec3 uLightColor;

// N: unit surface normal; positionEye: the surface point; lightEye: the light position, all in eye space.
vec3 phongLighting(vec3 N, vec3 positionEye, vec3 lightEye) {
  vec3 L = normalize(lightEye - positionEye);
  // The camera sits at the eye-space origin, so the direction to the viewer is just -position.
  vec3 V = normalize(-positionEye);
  // The slides' form of the mirror direction; it equals reflect(-L, N).
  vec3 R = normalize(-reflect(L, N));
  float lambert = dot(N, L);
  vec3 colour = uAmbient + uLightColor * uDiffuse * max(lambert, 0.0);
  // No highlight on a surface that faces away from the light, even where R·V > 0.
  if (lambert > 0.0) {
    colour += uLightColor * uSpecular * pow(max(dot(R, V), 0.0), uShininess);
  }
  return clamp(colour, 0.0, 1.0);
}
