// The Blinn-Phong variant of the lighting model, in eye space: the Phong model of lighting.glsl with the half vector
// H = normalize(L + V) and (N·H)^shininess in place of (R·V)^shininess, under the same N·L > 0 guard.
// Uses: the uniforms of lighting.glsl (include it first). Inputs are eye-space vectors.

// N: unit surface normal; positionEye: the surface point; lightEye: the light position, all in eye space.
vec3 blinnPhongLighting(vec3 N, vec3 positionEye, vec3 lightEye) {
  vec3 L = normalize(lightEye - positionEye);
  vec3 V = normalize(-positionEye);
  // Halfway between the directions to the light and to the viewer: N·H is 1 where R·V is 1, and falls off slower.
  vec3 H = normalize(L + V);
  float lambert = dot(N, L);
  vec3 colour = uAmbient + uLightColor * uDiffuse * max(lambert, 0.0);
  if (lambert > 0.0) {
    colour += uLightColor * uSpecular * pow(max(dot(N, H), 0.0), uShininess);
  }
  return clamp(colour, 0.0, 1.0);
}
