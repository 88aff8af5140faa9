// Two point lights with distance attenuation, fragment stage, in eye space: each light adds its Phong diffuse and
// specular terms scaled by 1 / (1 + k·d²), d the distance from the fragment to the light (eye space keeps lengths).
// Uses the package's material (uAmbient, uDiffuse, uSpecular, uShininess) and uPointLights[2] (world space),
// uPointColors[2] and uAttenuation (k).

uniform vec3 uAmbient;
uniform vec3 uDiffuse;
uniform vec3 uSpecular;
uniform float uShininess;
uniform vec3 uPointLights[2];
uniform vec3 uPointColors[2];
uniform float uAttenuation;

in vec3 vPositionEye;
in vec3 vNormalEye;
out vec4 fragColor;

void main() {
  vec3 N = normalize(vNormalEye);
  vec3 V = normalize(-vPositionEye);
  vec3 colour = uAmbient;
  for (int i = 0; i < 2; i++) {
    vec3 toLight = (viewMatrix * vec4(uPointLights[i], 1.0)).xyz - vPositionEye;
    float d = length(toLight);
    vec3 L = normalize(toLight);
    vec3 light = uPointColors[i] / (1.0 + uAttenuation * d * d);
    float lambert = dot(N, L);
    colour += light * uDiffuse * max(lambert, 0.0);
    // As in the course's Phong: no highlight on a side that faces away from this light.
    if (lambert > 0.0) colour += light * uSpecular * pow(max(dot(reflect(-L, N), V), 0.0), uShininess);
  }
  fragColor = vec4(clamp(colour, 0.0, 1.0), 1.0);
}
