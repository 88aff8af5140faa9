import { customModel, type ShadingModel } from '../models/shadingModels';
import type { StudentProgram, StudentShaders } from '../props/shadersProp';

/**
 * The programs the viewports compile: the `shaders` prop's, and for each model made by `defineShadingModel` that it
 * does not replace, the model's own GLSL (drawn as a student program is: complete or a body, with its bindings). The
 * same object when there is none to add, so what depends on it keeps its identity.
 */
export function withModelPrograms(shaders: StudentShaders, models: readonly ShadingModel[]): StudentShaders {
  let programs: Record<string, StudentProgram> | null = null;
  for (const name of models) {
    const model = customModel(name);
    if (!model || shaders[name]) continue;
    programs ??= { ...shaders } as Record<string, StudentProgram>;
    const own: StudentProgram = { vertexShader: model.vertexShader, fragmentShader: model.fragmentShader };
    if (model.bindings) own.bindings = model.bindings as StudentProgram['bindings'];
    programs[name] = own;
  }
  return programs ?? shaders;
}
