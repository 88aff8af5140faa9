import { MODEL_REGISTRY, type ShadingModel } from '../models/shadingModels';
import type { ShaderPair } from '../props/shadersProp';
import { expandIncludes } from './expandIncludes';

// Every file of shaders/ but the colours program, as text, by file name (the build inlines them). The colours program
// (colors.*.glsl) is read by colorsShaders.ts, which only the renderer's chunk loads; the lab reads its starters.
const FILES: Readonly<Record<string, string>> = Object.fromEntries(
  Object.entries(
    import.meta.glob<string>(['../../../../shaders/*.glsl', '!../../../../shaders/colors.*.glsl'], {
      query: '?raw',
      import: 'default',
      eager: true,
    }),
  ).map(([path, text]) => [path.slice(path.lastIndexOf('/') + 1), text]),
);

/** The text of a file of `shaders/`; a name that is not there is a bug of the registry, said at once. */
function glslFile(name: string): string {
  const text = FILES[name];
  if (text === undefined) throw new Error(`shading-viewports: shaders/${name} does not exist`);
  return text;
}

/**
 * Our own include files, by the name used in `#include "name"` (three's chunks use `#include <name>`): every file of
 * `shaders/` that is not a stage (`<model>.vert.glsl`, `<model>.frag.glsl`), in file-name order.
 */
export const INCLUDES: Readonly<Record<string, string>> = Object.fromEntries(
  Object.keys(FILES)
    .filter((name) => !/\.(vert|frag)\.glsl$/.test(name))
    .sort()
    .map((name) => [name, glslFile(name)]),
);

/**
 * Replaces each `#include "file.glsl"` line by that file (`expandIncludes`); three's `#include <chunk>` lines are left
 * to three. A problem (an include we do not have, a loop) is a bug of shaders/, thrown at once.
 */
export function resolveIncludes(source: string, includes: Readonly<Record<string, string>> = INCLUDES): string {
  const expanded = expandIncludes(source, {
    read: (name) => {
      const text = includes[name];
      return text === undefined ? undefined : { id: name, text };
    },
  });
  if ('problem' in expanded) throw new Error(`shading-viewports: GLSL ${expanded.problem.message}`);
  return expanded.text;
}

export type { ShaderPair } from '../props/shadersProp';

function eachModel(pair: (vertex: string, fragment: string) => ShaderPair): Record<ShadingModel, ShaderPair> {
  return Object.fromEntries(
    MODEL_REGISTRY.map((entry) => [entry.name, pair(glslFile(entry.vertex), glslFile(entry.fragment))]),
  ) as Record<ShadingModel, ShaderPair>;
}

/** The shaders of each shading model, from the files its registry entry names. */
export const SHADER_SOURCES: Record<ShadingModel, ShaderPair> = eachModel((vertex, fragment) => ({
  vertexShader: resolveIncludes(vertex),
  fragmentShader: resolveIncludes(fragment),
}));

/**
 * The shaders of each shading model as the files in `shaders/` are written, with their `#include "…"` lines: a starting
 * point for student shaders (the `shaders` prop resolves the same includes).
 */
export const BUILT_IN_SHADERS: Record<ShadingModel, ShaderPair> = eachModel((vertexShader, fragmentShader) => ({
  vertexShader,
  fragmentShader,
}));
