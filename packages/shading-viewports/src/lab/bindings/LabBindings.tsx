import { useEffect, useLayoutEffect, useMemo, useRef } from 'react';
import type { StudentProgram } from '../../index';
import type { ShadingModel } from '../../models/shadingModels';
import { programForm } from '../../programs/completeProgram';
import {
  ATTRIBUTE_SOURCES,
  isBindingConstant,
  type BindingConstant,
  type ShaderBindings,
} from '../../props/bindingVocabulary';
import { UNIFORM_SOURCES } from '../../props/uniformTable';
import { activeNames } from './activeNames';
import { probeContext } from './probeContext';
import type { ActiveNames, BindingRow } from './BindingRow';
import { explainBinding } from './explainBinding';
import { mergeActiveNames, proposeBindings } from './proposeBindings';

const sameBindings = (a: ShaderBindings, b: ShaderBindings) => JSON.stringify(a) === JSON.stringify(b);

function withBinding(
  bindings: ShaderBindings,
  row: BindingRow,
  source: string | BindingConstant | null,
): ShaderBindings {
  const table = row.kind === 'attribute' ? 'attributes' : 'uniforms';
  const next: Record<string, unknown> = { ...bindings[table] };
  if (source === null) delete next[row.name];
  else next[row.name] = source;
  return { ...bindings, [table]: next };
}

function readConstant(text: string): BindingConstant | null {
  const numbers = text
    .split(/[\s,]+/)
    .filter(Boolean)
    .map(Number);
  const value = numbers.length === 1 ? numbers[0] : numbers;
  return isBindingConstant(value) ? value : null;
}

export interface LabBindingsProps {
  models: readonly ShadingModel[];
  programs: Partial<Record<ShadingModel, StudentProgram>>;
  bindings: ShaderBindings;
  onChange: (bindings: ShaderBindings) => void;
}

/**
 * The bindings table of complete programs (their own names): one row per active attribute and uniform of the linked
 * programs, its value proposed from the name where it is obvious (and taken), editable, and a wrong one explained.
 */
export function LabBindings({ models, programs, bindings, onChange }: LabBindingsProps) {
  // Each program's names, or its last ones while its new text does not compile (a table of a failing program would
  // say that every binding is of a name it lacks).
  const lastNames = useRef<Partial<Record<ShadingModel, ActiveNames>>>({});
  const active = useMemo(() => {
    const gl = probeContext();
    const lists: ActiveNames[] = [];
    let complete = 0;
    let unknown = 0;
    for (const model of models) {
      const program = programs[model];
      if (!program || !programForm(program).complete) continue;
      complete++;
      const names = gl ? activeNames(gl, program.vertexShader, program.fragmentShader) : null;
      if (names?.ok) lastNames.current[model] = names;
      const known = lastNames.current[model];
      if (known) lists.push(known);
      else unknown++;
    }
    return complete === 0 ? null : { list: mergeActiveNames(...lists), probed: gl !== null, complete: unknown === 0 };
  }, [models, programs]);
  const proposal = useMemo(
    () => (active?.complete ? proposeBindings(active.list, bindings) : null),
    [active, bindings],
  );

  // Bindings replaced from outside (an opened hand-in, a property) come with sources whose programs are not compiled
  // yet: until they are, the names listed are the old programs' (the starters' uKa…), and none is guessed from them.
  const sent = useRef(bindings);
  const stale = useRef<LabBindingsProps['programs'] | null>(null);
  useLayoutEffect(() => {
    if (bindings !== sent.current) stale.current = programs;
    sent.current = bindings;
  }, [bindings]); // eslint-disable-line react-hooks/exhaustive-deps -- the programs of the moment the bindings change

  // Obvious names are bound as soon as they are seen; the table marks them as guesses.
  useEffect(() => {
    if (programs === stale.current) return;
    if (
      proposal &&
      proposal.rows.some((row) => row.guessed && !row.problem) &&
      !sameBindings(proposal.bindings, bindings)
    ) {
      sent.current = proposal.bindings;
      onChange(proposal.bindings);
    }
  }, [proposal, bindings, onChange, programs]);

  if (!active) return null;
  if (!active.probed)
    return (
      <p className="sv-lab-bindings">
        Without WebGL here the lab cannot list the programs' names; the bindings are those of the starters or the
        hand-in.
      </p>
    );
  if (!active.complete)
    return <p className="sv-lab-bindings">The bindings table fills once every program has compiled.</p>;
  const rows = (proposal?.rows ?? []).filter((row) => row.by !== 'three');
  return (
    // A binding of a name the programs do not use (yet: a starter declares uniforms its TODO will read) is no problem.
    <details
      className="sv-lab-bindings"
      open={rows.some((row) => row.problem !== null && row.problem !== 'not-in-program')}
      data-lab-bindings=""
    >
      <summary>Bindings: your names → the package's values ({rows.length})</summary>
      <table>
        <thead>
          <tr>
            <th>name</th>
            <th>type</th>
            <th>reads</th>
            <th />
          </tr>
        </thead>
        <tbody>
          {rows.map((row) => {
            const sources = row.kind === 'attribute' ? ATTRIBUTE_SOURCES : UNIFORM_SOURCES;
            const constant = row.source !== null && typeof row.source !== 'string';
            const unused = row.problem === 'not-in-program';
            const problem = unused ? null : explainBinding(row);
            return (
              <tr key={`${row.kind}:${row.name}`} data-lab-binding={row.name}>
                <td>
                  <code>{row.name}</code>
                </td>
                <td>{row.type ?? '—'}</td>
                <td>
                  {row.by === 'package' ? (
                    'the package (its own name)'
                  ) : (
                    <>
                      <select
                        aria-label={`${row.name} reads`}
                        value={constant ? '(constant)' : typeof row.source === 'string' ? row.source : ''}
                        onChange={(event) => {
                          const value = event.target.value;
                          onChange(
                            withBinding(
                              bindings,
                              row,
                              value === ''
                                ? null
                                : value === '(constant)'
                                  ? row.type === 'float'
                                    ? 1
                                    : [1, 1, 1]
                                  : value,
                            ),
                          );
                        }}
                      >
                        <option value="">(nothing)</option>
                        {typeof row.source === 'string' && !sources.includes(row.source) && (
                          <option value={row.source}>{row.source}</option>
                        )}
                        {sources.map((source) => (
                          <option key={source} value={source}>
                            {source}
                          </option>
                        ))}
                        <option value="(constant)">a constant…</option>
                      </select>
                      {constant && (
                        <input
                          aria-label={`${row.name} constant`}
                          defaultValue={Array.isArray(row.source) ? row.source.join(', ') : String(row.source)}
                          size={14}
                          onBlur={(event) => {
                            const value = readConstant(event.target.value);
                            if (value !== null) onChange(withBinding(bindings, row, value));
                          }}
                        />
                      )}
                    </>
                  )}
                </td>
                <td className={problem ? 'sv-lab-problem' : undefined}>
                  {problem ??
                    (unused ? 'not used by the programs (yet)' : row.guessed ? 'guessed from the name: check it' : '')}
                </td>
              </tr>
            );
          })}
        </tbody>
      </table>
    </details>
  );
}
