import type { ShaderBindings } from '../props/bindingVocabulary';
import { checkBindingsValue } from '../props/shadersProp';
import { UNIFORM_SOURCES } from '../props/uniformTable';
import type { ConfigProblem } from './schema';

/** Checked bindings: the bindings, or null with the problems found. */
export interface CheckedBindings {
  bindings: ShaderBindings | null;
  problems: ConfigProblem[];
}

/**
 * The `bindings` of a config, of a submission's bindings.json or of the lab, checked by the `shaders` prop's own
 * check of bindings: one problem per mistake, `name` its key path (`bindings.uniforms.uKa`). `where` (`the config`,
 * `alice/bindings.json`) starts each sentence; null leaves the sentence as the check says it (the lab's share link).
 * Absent bindings are `{}`.
 */
export function checkBindings(where: string | null, input: unknown): CheckedBindings {
  const { bindings, problems } = checkBindingsValue('bindings', input, UNIFORM_SOURCES);
  if (problems.length === 0) return { bindings, problems: [] };
  return {
    bindings: null,
    problems: problems.map((p) => ({
      kind: 'config',
      name: p.name ?? 'bindings',
      message: where === null ? p.message : `${where}: ${p.message}`,
    })),
  };
}
