// Flat shading, fragment stage, in three's names: the face normal from the derivatives of the eye-space position,
// then the Phong lighting model. The package's uniforms are declared here; three declares viewMatrix.
in vec3 vPosEye;

uniform vec3 uLightPosition;   // world space: bring it to eye space with viewMatrix
uniform vec3 uLightColor;
uniform vec3 uAmbient;
uniform vec3 uDiffuse;
uniform vec3 uSpecular;
uniform float uShininess;

out vec4 fragColor;

void main() {
  // TODO: N = normalize(cross(dFdx(vPosEye), dFdy(vPosEye))), L, V, R =
  // normalize(-reflect(L, N)), the three terms.
  vec3 color = uAmbient;
  fragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
}
