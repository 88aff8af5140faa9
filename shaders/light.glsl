// The light's position brought from world space into eye space with three's view matrix.
// Included by every stage that lights (flat and Phong fragments, the Gouraud vertex stage).
// Uses: uLightPosition (world space) and three's built-in `viewMatrix`.

uniform vec3 uLightPosition;

vec3 lightPositionEye() {
  return (viewMatrix * vec4(uLightPosition, 1.0)).xyz;
}
