// Loaded on first use (the lab's editor chunk): CodeMirror 6 with GLSL highlighting, line numbers, undo and the
// driver's errors marked on the student's own lines.
import { defaultKeymap, history, historyKeymap } from '@codemirror/commands';
import {
  HighlightStyle,
  StreamLanguage,
  bracketMatching,
  indentOnInput,
  syntaxHighlighting,
} from '@codemirror/language';
import { shader } from '@codemirror/legacy-modes/mode/clike';
import { lintGutter, setDiagnostics, type Diagnostic } from '@codemirror/lint';
import { EditorState, type Extension } from '@codemirror/state';
import {
  EditorView,
  drawSelection,
  highlightActiveLine,
  highlightActiveLineGutter,
  keymap,
  lineNumbers,
  scrollPastEnd,
} from '@codemirror/view';
import { tags } from '@lezer/highlight';

/** A line of a tab's source the driver's log points at. */
export interface EditorMark {
  line: number;
  message: string;
  /** A driver's warning is marked in another colour than an error. */
  severity: 'error' | 'warning';
}

/** What the lab needs of its editor: one view, one document per tab, each with its own undo history. */
export interface GlslEditor {
  /** Shows `tab`, creating its document from `text` the first time. */
  show(tab: string, text: string, label: string): void;
  /** Replaces a tab's text (a share link, an opened submission) as one undoable change. */
  setText(tab: string, text: string): void;
  /** The marks of a tab (its errors), replacing the old ones. */
  setMarks(tab: string, marks: readonly EditorMark[]): void;
  focus(): void;
  destroy(): void;
}

const glsl = StreamLanguage.define(shader);

const highlight = HighlightStyle.define([
  { tag: tags.keyword, color: '#c792ea' },
  { tag: [tags.typeName, tags.standard(tags.variableName)], color: '#82aaff' },
  { tag: [tags.number, tags.bool], color: '#f78c6c' },
  { tag: tags.comment, color: '#8b949e', fontStyle: 'italic' },
  { tag: [tags.meta, tags.processingInstruction], color: '#ffcb6b' },
  { tag: tags.string, color: '#c3e88d' },
  { tag: tags.operator, color: '#89ddff' },
]);

const theme = EditorView.theme(
  {
    '&': { backgroundColor: '#1b1b1b', color: '#e8e8e8', fontSize: '13px', height: '100%' },
    '.cm-content': { fontFamily: 'ui-monospace, Menlo, Consolas, monospace', caretColor: '#ffffff' },
    '.cm-scroller': { fontFamily: 'ui-monospace, Menlo, Consolas, monospace', lineHeight: '1.45' },
    '.cm-gutters': { backgroundColor: '#161616', color: '#8a8a8a', border: 'none' },
    '.cm-activeLine': { backgroundColor: '#ffffff0d' },
    '.cm-activeLineGutter': { backgroundColor: '#ffffff14' },
    // Inset: the editor fills a box that clips what is drawn outside it (an outline outside would not be seen).
    '&.cm-focused': { outline: '2px solid #6aa0ff', outlineOffset: '-2px' },
    '&.cm-focused .cm-selectionBackground, .cm-selectionBackground': { backgroundColor: '#3d5a8a !important' },
    '.cm-lintRange-error': { backgroundImage: 'none', textDecoration: 'underline wavy #ff6b6b' },
    '.cm-diagnostic-error': { borderLeftColor: '#ff6b6b' },
    '.cm-lintRange-warning': { backgroundImage: 'none', textDecoration: 'underline wavy #e5c07b' },
    '.cm-diagnostic-warning': { borderLeftColor: '#e5c07b' },
    '.cm-tooltip': { backgroundColor: '#2a2a2a', color: '#f0f0f0', border: '1px solid #555' },
  },
  { dark: true },
);

/**
 * Creates the editor in `parent`. `onChange(tab, text)` follows every edit. Tab moves the focus on (the editor does
 * not trap it: keyboard users leave it as they entered); Ctrl/Cmd-Z and Shift-Ctrl/Cmd-Z undo and redo.
 */
export function createGlslEditor(parent: HTMLElement, onChange: (tab: string, text: string) => void): GlslEditor {
  const states = new Map<string, EditorState>();
  const marks = new Map<string, readonly EditorMark[]>();
  let current: string | null = null;

  const extensions = (tab: string, label: string): Extension[] => [
    lineNumbers(),
    highlightActiveLineGutter(),
    history(),
    drawSelection(),
    indentOnInput(),
    bracketMatching(),
    highlightActiveLine(),
    lintGutter(),
    glsl,
    syntaxHighlighting(highlight),
    keymap.of([...defaultKeymap, ...historyKeymap]),
    theme,
    // A long line wraps at the editor's width instead of running out of view (a phone, a narrow editor).
    EditorView.lineWrapping,
    // The last lines can be scrolled up to the top: a starter's TODO near its end opens at the top of the editor.
    scrollPastEnd(),
    EditorView.contentAttributes.of({ 'aria-label': `${label} (GLSL source)` }),
    EditorView.updateListener.of((update) => {
      if (update.docChanged) onChange(tab, update.state.doc.toString());
    }),
    // An explicit Tab stop (it is one already, as contenteditable): what makes the scrolling editor a region that
    // keyboard users and axe (scrollable-region-focusable, WCAG 2.1.1) see can be reached.
    EditorView.contentAttributes.of({ tabindex: '0' }),
  ];

  const view = new EditorView({ parent });

  const diagnostics = (state: EditorState, list: readonly EditorMark[]): Diagnostic[] =>
    list.map((mark) => {
      const line = state.doc.line(Math.min(Math.max(1, mark.line), state.doc.lines));
      return {
        from: line.from,
        to: line.to,
        severity: mark.severity,
        message: mark.message,
        source: `line ${mark.line}`,
      };
    });

  const withMarks = (tab: string, state: EditorState): EditorState =>
    state.update(setDiagnostics(state, diagnostics(state, marks.get(tab) ?? []))).state;

  return {
    show(tab, text, label) {
      if (current !== null) states.set(current, view.state);
      current = tab;
      let state = states.get(tab);
      const first = !state;
      if (!state) {
        state = withMarks(tab, EditorState.create({ doc: text, extensions: extensions(tab, label) }));
        states.set(tab, state);
      }
      view.setState(state);
      // A tab shown the first time opens at its TODO (a starter's), near the top of the editor: in view even where only
      // the editor's first lines are on the screen (a phone). The editor's own scroller moves, never the page.
      const todo = first ? text.indexOf('TODO') : -1;
      // After the view has measured its lines (wrapped ones are taller than estimated).
      if (todo >= 0)
        requestAnimationFrame(() =>
          view.requestMeasure({
            read: () => view.lineBlockAt(todo).top,
            write: (top) => {
              if (current === tab) view.scrollDOM.scrollTop = Math.max(0, top - 40);
            },
          }),
        );
    },
    setText(tab, text) {
      if (tab === current) {
        if (view.state.doc.toString() !== text)
          view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
        return;
      }
      const state = states.get(tab);
      if (state && state.doc.toString() !== text)
        states.set(tab, state.update({ changes: { from: 0, to: state.doc.length, insert: text } }).state);
    },
    setMarks(tab, list) {
      marks.set(tab, list);
      if (tab === current) view.dispatch(setDiagnostics(view.state, diagnostics(view.state, list)));
      else {
        const state = states.get(tab);
        if (state) states.set(tab, withMarks(tab, state));
      }
    },
    focus: () => view.focus(),
    destroy: () => view.destroy(),
  };
}
