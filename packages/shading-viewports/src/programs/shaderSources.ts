import lighting from '../../../../shaders/lighting.glsl?raw';
import light from '../../../../shaders/light.glsl?raw';
import normal from '../../../../shaders/normal.glsl?raw';
import point from '../../../../shaders/point.glsl?raw';
import flatVertex from '../../../../shaders/flat.vert.glsl?raw';
import flatFragment from '../../../../shaders/flat.frag.glsl?raw';
import gouraudVertex from '../../../../shaders/gouraud.vert.glsl?raw';
import gouraudFragment from '../../../../shaders/gouraud.frag.glsl?raw';
import phongVertex from '../../../../shaders/phong.vert.glsl?raw';
import phongFragment from '../../../../shaders/phong.frag.glsl?raw';
import type { ShadingModel } from '../core/shadingModels';

/** Our own include files, by the name used in `#include "name"` (three's chunks use `#include <name>`). */
export const INCLUDES: Readonly<Record<string, string>> = {
  'lighting.glsl': lighting,
  'light.glsl': light,
  'normal.glsl': normal,
  'point.glsl': point,
};

const OWN_INCLUDE = /^[ \t]*#include[ \t]+"([\w.-]+)"[ \t]*$/gm;

/** Replaces each `#include "file.glsl"` line by that file; three's `#include <chunk>` lines are left to three. */
export function resolveIncludes(source: string, includes: Readonly<Record<string, string>> = INCLUDES): string {
  return source.replace(OWN_INCLUDE, (_line, name: string) => {
    const included = includes[name];
    if (included === undefined) throw new Error(`Unknown GLSL include "${name}"`);
    return resolveIncludes(included, includes);
  });
}

/** A vertex and fragment shader pair, includes resolved, as handed to `THREE.ShaderMaterial`. */
export interface ShaderPair {
  vertexShader: string;
  fragmentShader: string;
}

/** The shaders of each shading model, from the files in `shaders/`. */
export const SHADER_SOURCES: Record<ShadingModel, ShaderPair> = {
  flat: { vertexShader: resolveIncludes(flatVertex), fragmentShader: resolveIncludes(flatFragment) },
  gouraud: { vertexShader: resolveIncludes(gouraudVertex), fragmentShader: resolveIncludes(gouraudFragment) },
  phong: { vertexShader: resolveIncludes(phongVertex), fragmentShader: resolveIncludes(phongFragment) },
};

/**
 * The shaders of each shading model as the files in `shaders/` are written, with their `#include "…"` lines: a starting
 * point for student shaders (the `shaders` prop resolves the same includes).
 */
export const BUILT_IN_SHADERS: Record<ShadingModel, ShaderPair> = {
  flat: { vertexShader: flatVertex, fragmentShader: flatFragment },
  gouraud: { vertexShader: gouraudVertex, fragmentShader: gouraudFragment },
  phong: { vertexShader: phongVertex, fragmentShader: phongFragment },
};
