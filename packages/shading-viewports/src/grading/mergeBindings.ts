import type { ShaderBindings } from '../props/bindingVocabulary';

/** A config's bindings with a submission's own (its bindings.json, or the lab's) over them, name by name. */
export function mergeBindings(course: ShaderBindings, own: ShaderBindings): ShaderBindings {
  return { attributes: { ...course.attributes, ...own.attributes }, uniforms: { ...course.uniforms, ...own.uniforms } };
}
