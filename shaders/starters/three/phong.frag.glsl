// Phong shading, fragment stage, in three's names: the re-normalised interpolated normal and the Phong lighting
// model per fragment. The package's uniforms are declared here; three declares viewMatrix.
in vec3 vPosEye;
in vec3 vNormalEye;

uniform vec3 uLightPosition;   // world space: bring it to eye space with viewMatrix
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uDiffuse;
uniform vec3 uSpecular;
uniform float uShininess;

out vec4 fragColor;

void main() {
  vec3 N = normalize(vNormalEye);
  // TODO: L, V = normalize(-vPosEye) and R = normalize(-reflect(L, N)),
  // then the three terms.
  vec3 color = uAmbient;
  fragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
}
