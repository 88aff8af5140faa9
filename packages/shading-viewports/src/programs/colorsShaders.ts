import type { ShaderPair } from '../props/shadersProp';

// shaders/colors.vert.glsl and colors.frag.glsl, as text: read here, not with the models' files (shaderSources.ts), so
// that only the renderer's chunk, which draws mode="colors", carries them.
const FILES = import.meta.glob<string>('../../../../shaders/colors.*.glsl', {
  query: '?raw',
  import: 'default',
  eager: true,
});

function colorsFile(name: string): string {
  const entry = Object.entries(FILES).find(([path]) => path.endsWith(`/${name}`));
  if (!entry) throw new Error(`shading-viewports: shaders/${name} does not exist`);
  return entry[1];
}

/** The program of `mode="colors"`, the same in every viewport: vertex colours blended, unlit (no includes). */
export const COLORS_SHADERS: ShaderPair = {
  vertexShader: colorsFile('colors.vert.glsl'),
  fragmentShader: colorsFile('colors.frag.glsl'),
};
