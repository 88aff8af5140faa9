import { useCallback, useMemo, type Dispatch, type SetStateAction } from 'react';
import { SHADING_MODEL_LABELS, type ShadingModel } from '../../models/shadingModels';
import type { ModelRuns } from '../run/ModelRun';
import type { LabState } from '../state/LabState';
import { compileMarks } from './compileMarks';
import type { EditorMark } from './glslEditor';
import type { EditorTab } from './LabEditorView';

const STAGES = ['vertex', 'fragment'] as const;
const key = (stage: 'vertex' | 'fragment') => (stage === 'vertex' ? 'vertexShader' : 'fragmentShader');

/**
 * The editor's tabs (one per model and stage), the errors on the students' lines (a tab with an error, or both tabs of
 * a program that did not link, marked), and the change of a tab's text into the state.
 */
export function useEditorTabs(state: LabState, runs: ModelRuns, setState: Dispatch<SetStateAction<LabState>>) {
  const marks = useMemo(() => {
    const all: Record<string, EditorMark[]> = {};
    for (const model of state.models) {
      const run = runs[model];
      // A program that compiled: the driver's warnings alone, in the warnings' colour.
      if (run?.status === 'ok') for (const mark of run.warnings) (all[`${model}.${mark.stage}`] ??= []).push(mark);
      if (run?.status !== 'error' || !run.error) continue;
      for (const mark of compileMarks(run.error)) (all[`${model}.${mark.stage}`] ??= []).push(mark);
    }
    return all;
  }, [runs, state.models]);
  const tabs: EditorTab[] = useMemo(
    () =>
      state.models.flatMap((model) =>
        STAGES.map((stage) => ({
          id: `${model}.${stage}`,
          label: `${SHADING_MODEL_LABELS[model]} · ${stage}`,
          text: state.sources[model]?.[key(stage)] ?? '',
          failed:
            runs[model]?.status === 'error' &&
            ((marks[`${model}.${stage}`]?.length ?? 0) > 0 ||
              !(marks[`${model}.vertex`] || marks[`${model}.fragment`])),
        })),
      ),
    [state.models, state.sources, runs, marks],
  );
  const onChange = useCallback(
    (id: string, text: string) => {
      const [model, stage] = id.split('.') as [ShadingModel, 'vertex' | 'fragment'];
      setState((old) => {
        const sources = old.sources[model] ?? { vertexShader: '', fragmentShader: '' };
        if (sources[key(stage)] === text) return old;
        return { ...old, sources: { ...old.sources, [model]: { ...sources, [key(stage)]: text } } };
      });
    },
    [setState],
  );
  return { tabs, marks, onChange };
}
