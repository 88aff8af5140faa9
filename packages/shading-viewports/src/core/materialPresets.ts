/** An RGB triple with components in [0, 1], used by the shader exactly as written (no colour-space conversion). */
export type Rgb = readonly [number, number, number];

/** Phong material coefficients: ambient, diffuse and specular colours and the specular exponent. */
export interface PhongMaterial {
  ambient: Rgb;
  diffuse: Rgb;
  specular: Rgb;
  shininess: number;
}

// The classic OpenGL material table (as published with the "teapots" example and widely reprinted):
// ambient, diffuse, specular, and shininess given there as a fraction of 128.
function preset(ambient: Rgb, diffuse: Rgb, specular: Rgb, shininessFraction: number): PhongMaterial {
  return { ambient, diffuse, specular, shininess: shininessFraction * 128 };
}

/** Named materials from the classic OpenGL table; `plastic` is its red plastic and `rubber` its yellow rubber. */
export const MATERIAL_PRESETS = {
  gold: preset([0.24725, 0.1995, 0.0745], [0.75164, 0.60648, 0.22648], [0.628281, 0.555802, 0.366065], 0.4),
  bronze: preset([0.2125, 0.1275, 0.054], [0.714, 0.4284, 0.18144], [0.393548, 0.271906, 0.166721], 0.2),
  silver: preset([0.19225, 0.19225, 0.19225], [0.50754, 0.50754, 0.50754], [0.508273, 0.508273, 0.508273], 0.4),
  copper: preset([0.19125, 0.0735, 0.0225], [0.7038, 0.27048, 0.0828], [0.256777, 0.137622, 0.086014], 0.1),
  brass: preset(
    [0.329412, 0.223529, 0.027451],
    [0.780392, 0.568627, 0.113725],
    [0.992157, 0.941176, 0.807843],
    0.21794872,
  ),
  chrome: preset([0.25, 0.25, 0.25], [0.4, 0.4, 0.4], [0.774597, 0.774597, 0.774597], 0.6),
  emerald: preset([0.0215, 0.1745, 0.0215], [0.07568, 0.61424, 0.07568], [0.633, 0.727811, 0.633], 0.6),
  jade: preset([0.135, 0.2225, 0.1575], [0.54, 0.89, 0.63], [0.316228, 0.316228, 0.316228], 0.1),
  obsidian: preset([0.05375, 0.05, 0.06625], [0.18275, 0.17, 0.22525], [0.332741, 0.328634, 0.346435], 0.3),
  pearl: preset([0.25, 0.20725, 0.20725], [1, 0.829, 0.829], [0.296648, 0.296648, 0.296648], 0.088),
  ruby: preset([0.1745, 0.01175, 0.01175], [0.61424, 0.04136, 0.04136], [0.727811, 0.626959, 0.626959], 0.6),
  turquoise: preset([0.1, 0.18725, 0.1745], [0.396, 0.74151, 0.69102], [0.297254, 0.30829, 0.306678], 0.1),
  plastic: preset([0, 0, 0], [0.5, 0, 0], [0.7, 0.6, 0.6], 0.25),
  'white-plastic': preset([0, 0, 0], [0.55, 0.55, 0.55], [0.7, 0.7, 0.7], 0.25),
  'cyan-plastic': preset([0, 0.1, 0.06], [0, 0.50980392, 0.50980392], [0.50196078, 0.50196078, 0.50196078], 0.25),
  rubber: preset([0.05, 0.05, 0], [0.5, 0.5, 0.4], [0.7, 0.7, 0.04], 0.078125),
  'red-rubber': preset([0.05, 0, 0], [0.5, 0.4, 0.4], [0.7, 0.04, 0.04], 0.078125),
  'black-rubber': preset([0.02, 0.02, 0.02], [0.01, 0.01, 0.01], [0.4, 0.4, 0.4], 0.078125),
} as const satisfies Record<string, PhongMaterial>;

/** The name of a built-in material. */
export type MaterialPresetName = keyof typeof MATERIAL_PRESETS;

/** The built-in material names, in table order. */
export const MATERIAL_PRESET_NAMES = Object.keys(MATERIAL_PRESETS) as MaterialPresetName[];

/** True when `name` names a built-in material. */
export function isMaterialPresetName(name: unknown): name is MaterialPresetName {
  return typeof name === 'string' && Object.prototype.hasOwnProperty.call(MATERIAL_PRESETS, name);
}
