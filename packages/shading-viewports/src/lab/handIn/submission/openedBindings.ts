import { mergeBindings } from '../../../grading/mergeBindings';
import type { ShaderBindings } from '../../../props/bindingVocabulary';
import type { LabSources } from '../../state/LabState';

/** The entries of `bindings` whose name some source of `sources` mentions (as a whole word). */
function mentioned(bindings: ShaderBindings, sources: readonly LabSources[]): ShaderBindings {
  const text = sources.map((s) => `${s.vertexShader}\n${s.fragmentShader}`).join('\n');
  const keep = (entries: Readonly<Record<string, unknown>> | undefined) =>
    Object.fromEntries(
      Object.entries(entries ?? {}).filter(([name]) =>
        new RegExp(`\\b${name.replace(/[^\w]/g, '\\$&')}\\b`).test(text),
      ),
    );
  return { attributes: keep(bindings.attributes), uniforms: keep(bindings.uniforms) } as ShaderBindings;
}

/**
 * The bindings a lab takes from an opened hand-in: with a config (`defaults` null), the hand-in's own bindings.json
 * alone, which the lab lays over the config's as the grader does; without one, the convention's names (`defaults`,
 * the course's) that the opened sources mention, with bindings.json over them. Never the starters' bindings as they
 * were: a name the hand-in does not use (the starters' `uKa`, `uNormalMatrix`) is not kept, and so is not in a
 * downloaded bindings.json.
 */
export function openedBindings(
  own: ShaderBindings,
  sources: Readonly<Partial<Record<string, LabSources>>>,
  defaults: ShaderBindings | null,
): ShaderBindings {
  if (!defaults) return own;
  const merged = mergeBindings(mentioned(defaults, Object.values(sources) as LabSources[]), own);
  const nonEmpty = (entries: Readonly<Record<string, unknown>> | undefined) =>
    entries && Object.keys(entries).length > 0 ? entries : undefined;
  const attributes = nonEmpty(merged.attributes);
  const uniforms = nonEmpty(merged.uniforms);
  return { ...(attributes && { attributes }), ...(uniforms && { uniforms }) } as ShaderBindings;
}
