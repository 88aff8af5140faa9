import type { ShadingModel } from '../../models/shadingModels';
import type { ShaderBindings } from '../../props/bindingVocabulary';
import type { LabConvention, LabSources } from './LabState';

// shaders/starters/<convention>/<model>.<vert|frag>.glsl, read once (the lab's own chunk; the package's shaders are not these).
const FILES = import.meta.glob<string>('../../../../../shaders/starters/*/*.glsl', {
  query: '?raw',
  import: 'default',
  eager: true,
});

function file(convention: LabConvention, name: string): string | undefined {
  const entry = Object.entries(FILES).find(([path]) => path.endsWith(`/starters/${convention}/${name}`));
  return entry?.[1];
}

/** The conventions there are starters for, with a label each. */
export const LAB_CONVENTIONS: Readonly<Record<LabConvention, string>> = {
  course: "the course's own names (WebGL2, #version 300 es: aPosition, uMMatrix, uLightPos…)",
  three: "three's names (shader bodies: position, modelViewMatrix and the package's own uniforms)",
};

/**
 * A model's starter program in `convention`: it compiles and draws the mesh in its ambient colour, with the lighting
 * left for the student (a TODO where it goes). Blinn-Phong starts from Phong's files. Null for a model without one.
 */
export function starterSources(convention: LabConvention, model: ShadingModel): LabSources | null {
  const name = model === 'blinn-phong' ? 'phong' : model;
  const vertexShader = file(convention, `${name}.vert.glsl`);
  const fragmentShader = file(convention, `${name}.frag.glsl`);
  return vertexShader !== undefined && fragmentShader !== undefined ? { vertexShader, fragmentShader } : null;
}

// shaders/starters/course/bindings.json: the names of the course's grading config (CS360A's), as a hand-in carries them.
const BINDINGS = import.meta.glob<string>('../../../../../shaders/starters/*/bindings.json', {
  query: '?raw',
  import: 'default',
  eager: true,
});

/** The bindings the starters of `convention` need: the course's names bound; none for three's, which three and the package bind themselves. */
export function starterBindings(convention: LabConvention): ShaderBindings {
  const entry = Object.entries(BINDINGS).find(([path]) => path.endsWith(`/starters/${convention}/bindings.json`));
  return entry ? (JSON.parse(entry[1]) as ShaderBindings) : {};
}
