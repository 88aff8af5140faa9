import type { ShaderBindings } from '../props/bindingVocabulary';
import { PROP_TABLE } from '../props/propTable';
import type { ConfigProblem } from './schema';

/** Checked bindings: the bindings, or null with the problems found. */
export interface CheckedBindings {
  bindings: ShaderBindings | null;
  problems: ConfigProblem[];
}

/**
 * The `bindings` of a config, of a submission's bindings.json or of the lab, checked by the `shaders` prop's own
 * validation; `where` starts each sentence (`the config`, `alice/bindings.json`). Absent bindings are `{}`.
 */
export function checkBindings(where: string, input: unknown): CheckedBindings {
  if (input === undefined) return { bindings: {}, problems: [] };
  const errors: string[] = [];
  const resolved = PROP_TABLE.shaders.resolve(
    { phong: { vertexShader: 'x', fragmentShader: 'x', bindings: input } },
    errors,
  );
  if (errors.length === 0) return { bindings: resolved.phong?.bindings ?? {}, problems: [] };
  const sentences = errors.map((e) => e.replace(/^shaders\.phong\.bindings/, 'bindings'));
  return {
    bindings: null,
    problems: [{ kind: 'config', name: 'bindings', message: `${where}: ${sentences.join('; ')}` }],
  };
}
