// Cook-Torrance, fragment stage, in eye space: a Lambert diffuse term and the microfacet specular term D·F·G / (4·N·L·N·V)
// with the GGX (Trowbridge-Reitz) distribution D, Schlick's Fresnel F and Smith's geometry term G (Schlick-GGX,
// k = (r + 1)² / 8), r = uRoughness and α = r². Uses the package's material and light (uAmbient, uDiffuse, uSpecular,
// uLightColor, uLightPosition; not uShininess) and uRoughness and uF0 (the reflectance at normal incidence).

uniform vec3 uAmbient;
uniform vec3 uDiffuse;
uniform vec3 uSpecular;
uniform vec3 uLightColor;
uniform vec3 uLightPosition;
uniform float uRoughness;
uniform float uF0;

in vec3 vPositionEye;
in vec3 vNormalEye;
out vec4 fragColor;

const float PI = 3.14159265358979;

// Smith's masking of one direction, Schlick's approximation for GGX.
float smithG1(float NdotX, float k) {
  return NdotX / (NdotX * (1.0 - k) + k);
}

void main() {
  vec3 N = normalize(vNormalEye);
  vec3 lightEye = (viewMatrix * vec4(uLightPosition, 1.0)).xyz;
  vec3 L = normalize(lightEye - vPositionEye);
  vec3 V = normalize(-vPositionEye);
  vec3 H = normalize(L + V);
  float NdotL = max(dot(N, L), 0.0);
  float NdotV = max(dot(N, V), 0.0);
  float NdotH = max(dot(N, H), 0.0);
  float VdotH = max(dot(V, H), 0.0);
  // A roughness of 0 is a mirror: D would be infinite at one point and 0 elsewhere.
  float r = max(uRoughness, 0.02);
  float a2 = r * r * r * r;
  float q = NdotH * NdotH * (a2 - 1.0) + 1.0;
  float D = a2 / (PI * q * q);
  // (1 − V·H)⁵ as products: pow(x, y) is undefined in GLSL for x = 0 with y <= 0, and less exact than a product.
  float m = 1.0 - VdotH;
  float F = uF0 + (1.0 - uF0) * (m * m) * (m * m) * m;
  float k = (r + 1.0) * (r + 1.0) / 8.0;
  float G = smithG1(NdotL, k) * smithG1(NdotV, k);
  // The small constant keeps the division finite where N·V or N·L is 0 (there G is 0 too).
  float specular = D * F * G / max(4.0 * NdotL * NdotV, 1e-4);
  vec3 colour = uAmbient + uLightColor * (uDiffuse + uSpecular * specular) * NdotL;
  fragColor = vec4(clamp(colour, 0.0, 1.0), 1.0);
}
