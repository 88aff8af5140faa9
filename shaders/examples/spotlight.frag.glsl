// A spotlight, fragment stage, in eye space: the package's point light lights only inside a cone around
// uSpotDirection, with a smooth edge (smoothstep over the last uSpotSoftness degrees inside uSpotAngle).
// Uses the package's material and light (uAmbient, uDiffuse, uSpecular, uShininess, uLightColor, uLightPosition) and
// uSpotDirection (world space), uSpotAngle and uSpotSoftness (degrees).

uniform vec3 uAmbient;
uniform vec3 uDiffuse;
uniform vec3 uSpecular;
uniform float uShininess;
uniform vec3 uLightColor;
uniform vec3 uLightPosition;
uniform vec3 uSpotDirection;
uniform float uSpotAngle;
uniform float uSpotSoftness;

// cos θ written as 1 − 2·sin²(θ/2), the same number: a GPU computes the cosine of a small angle coarsely (the
// cone's edge would move by a level or more), the sine of a small angle well.
float coneCos(float angle) {
  float s = sin(0.5 * angle);
  return 1.0 - 2.0 * s * s;
}

in vec3 vPositionEye;
in vec3 vNormalEye;
out vec4 fragColor;

void main() {
  vec3 N = normalize(vNormalEye);
  vec3 lightEye = (viewMatrix * vec4(uLightPosition, 1.0)).xyz;
  vec3 L = normalize(lightEye - vPositionEye);
  vec3 V = normalize(-vPositionEye);
  // A direction turns with the view but does not move: the view matrix's upper 3x3 only.
  vec3 D = normalize(mat3(viewMatrix) * uSpotDirection);
  // The cosine of the angle between the spot's axis and the ray from the light to this fragment.
  float cosAngle = dot(-L, D);
  float outer = coneCos(radians(uSpotAngle));
  // smoothstep needs its first edge below its second: the soft edge is at least a tenth of a degree wide.
  float inner = coneCos(radians(max(uSpotAngle - max(uSpotSoftness, 0.1), 0.0)));
  float spot = smoothstep(outer, inner, cosAngle);
  float lambert = dot(N, L);
  vec3 lit = uLightColor * uDiffuse * max(lambert, 0.0);
  if (lambert > 0.0) lit += uLightColor * uSpecular * pow(max(dot(reflect(-L, N), V), 0.0), uShininess);
  fragColor = vec4(clamp(uAmbient + spot * lit, 0.0, 1.0), 1.0);
}
