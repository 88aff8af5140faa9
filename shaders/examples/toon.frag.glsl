// Toon (cel) shading, fragment stage, in eye space: the diffuse light cut into uBands flat bands and a highlight that
// is all or nothing. A lit fragment gets one of the levels 1/uBands, 2/uBands, … 1 (ceil), one facing away gets 0.
// Uses the package's material and light (uAmbient, uDiffuse, uSpecular, uShininess, uLightColor, uLightPosition) and uBands.

uniform vec3 uAmbient;
uniform vec3 uDiffuse;
uniform vec3 uSpecular;
uniform float uShininess;
uniform vec3 uLightColor;
uniform vec3 uLightPosition;
uniform float uBands;

in vec3 vPositionEye;
in vec3 vNormalEye;
out vec4 fragColor;

void main() {
  vec3 N = normalize(vNormalEye);
  vec3 lightEye = (viewMatrix * vec4(uLightPosition, 1.0)).xyz;
  vec3 L = normalize(lightEye - vPositionEye);
  vec3 V = normalize(-vPositionEye);
  float lambert = max(dot(N, L), 0.0);
  // A band count below one would divide by zero: one band is the least.
  float bands = max(uBands, 1.0);
  float band = ceil(lambert * bands) / bands;
  vec3 colour = uAmbient + uLightColor * uDiffuse * band;
  // The highlight is the specular colour, whole, where the Phong highlight would be brighter than one half.
  vec3 R = reflect(-L, N);
  if (lambert > 0.0 && pow(max(dot(R, V), 0.0), uShininess) > 0.5) colour += uLightColor * uSpecular;
  fragColor = vec4(clamp(colour, 0.0, 1.0), 1.0);
}
