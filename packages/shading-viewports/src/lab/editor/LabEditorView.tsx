import { useEffect, useRef, type KeyboardEvent } from 'react';
import { createGlslEditor, type EditorMark, type GlslEditor } from './glslEditor';

/** One tab of the editor: a model's stage. */
export interface EditorTab {
  /** `'<model>.<stage>'`, e.g. `'phong.fragment'`. */
  id: string;
  label: string;
  text: string;
  /** Whether its program has an error (the tab shows a mark). */
  failed: boolean;
}

export interface LabEditorViewProps {
  tabs: readonly EditorTab[];
  active: string;
  onTab: (id: string) => void;
  onChange: (id: string, text: string) => void;
  marks: Readonly<Record<string, readonly EditorMark[]>>;
}

/** The tab strip and the CodeMirror view under it (one view; each tab keeps its own document and undo history). */
export function LabEditorView({ tabs, active, onTab, onChange, marks }: LabEditorViewProps) {
  const host = useRef<HTMLDivElement>(null);
  const editor = useRef<GlslEditor | null>(null);
  const change = useRef(onChange);
  change.current = onChange;

  useEffect(() => {
    const created = createGlslEditor(host.current as HTMLDivElement, (tab, text) => change.current(tab, text));
    editor.current = created;
    return () => {
      created.destroy();
      editor.current = null;
    };
  }, []);

  // The view switches documents when the active tab changes, not when its text does (the effect below sets text).
  const activeTab = tabs.find((tab) => tab.id === active) ?? tabs[0];
  const shownTab = useRef(activeTab);
  shownTab.current = activeTab;
  const activeId = activeTab?.id;
  useEffect(() => {
    const tab = shownTab.current;
    if (tab) editor.current?.show(tab.id, tab.text, tab.label);
  }, [activeId]);

  // Text given from outside (a share link, an opened submission, a new starter) replaces the document; the editor's own
  // edits come back equal and change nothing.
  useEffect(() => {
    for (const tab of tabs) editor.current?.setText(tab.id, tab.text);
  }, [tabs]);

  useEffect(() => {
    for (const tab of tabs) editor.current?.setMarks(tab.id, marks[tab.id] ?? []);
  }, [marks, tabs]);

  // Arrow keys move along the tab strip (the ARIA tabs pattern).
  const onKeyDown = (event: KeyboardEvent<HTMLDivElement>) => {
    if (event.key !== 'ArrowRight' && event.key !== 'ArrowLeft') return;
    const index = tabs.findIndex((tab) => tab.id === active);
    const next = tabs[(index + (event.key === 'ArrowRight' ? 1 : tabs.length - 1)) % tabs.length];
    if (!next) return;
    event.preventDefault();
    onTab(next.id);
    (event.currentTarget.querySelector(`[data-lab-tab="${next.id}"]`) as HTMLElement | null)?.focus();
  };

  return (
    <div className="sv-lab-editor">
      <div role="tablist" aria-label="Shaders" className="sv-lab-tabs" onKeyDown={onKeyDown}>
        {tabs.map((tab) => (
          <button
            key={tab.id}
            type="button"
            role="tab"
            id={`sv-lab-tab-${tab.id}`}
            data-lab-tab={tab.id}
            aria-selected={tab.id === active}
            aria-controls="sv-lab-source"
            tabIndex={tab.id === active ? 0 : -1}
            className={tab.failed ? 'sv-lab-tab sv-lab-tab-failed' : 'sv-lab-tab'}
            onClick={() => onTab(tab.id)}
          >
            {tab.label}
            {tab.failed ? <span aria-label="(has errors)"> ●</span> : null}
          </button>
        ))}
      </div>
      <div
        id="sv-lab-source"
        role="tabpanel"
        aria-labelledby={`sv-lab-tab-${active}`}
        className="sv-lab-source"
        ref={host}
        data-lab-editor=""
      />
    </div>
  );
}
