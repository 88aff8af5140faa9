/** The GLSL type of a uniform. */
export type UniformType = 'float' | 'vec3';

/** One row of the uniform table: a uniform the shaders declare, its default and the leva control bound to it. */
export interface UniformRow {
  name: string;
  type: UniformType;
  default: number | readonly [number, number, number];
  control: string;
  meaning: string;
}

/**
 * Every custom uniform of the shaders in `shaders/`, once. A unit test reads the GLSL files and fails when a
 * declared uniform is missing here or a row here is declared nowhere, so no uniform can silently do nothing.
 * Defaults are those of the `light` prop and of the `gold` material.
 */
export const UNIFORM_TABLE: readonly UniformRow[] = [
  { name: 'uLightPosition', type: 'vec3', default: [3, 4, 5], control: 'light x, light y, light z', meaning: 'point light position, world space' },
  { name: 'uLightColor', type: 'vec3', default: [1, 1, 1], control: 'light color', meaning: 'light colour lc' },
  { name: 'uAmbient', type: 'vec3', default: [0.24725, 0.1995, 0.0745], control: 'ambient', meaning: 'material ambient colour ka' },
  { name: 'uDiffuse', type: 'vec3', default: [0.75164, 0.60648, 0.22648], control: 'diffuse', meaning: 'material diffuse colour kd' },
  { name: 'uSpecular', type: 'vec3', default: [0.628281, 0.555802, 0.366065], control: 'specular', meaning: 'material specular colour ks' },
  { name: 'uShininess', type: 'float', default: 51.2, control: 'shininess', meaning: 'specular exponent' },
  { name: 'uPointSize', type: 'float', default: 4, control: 'point size', meaning: 'vertex size in pixels, points mode' },
];
