/**
 * What makes a shader source no program at all, or null when it has code: `'empty'` (no characters), `'whitespace'`
 * (only spaces and line breaks) or `'comments'` (only `//` and `/* … *\/` comments and whitespace). Such a source
 * draws nothing of its author's: the grader and the lab's verdict give it no marks rather than draw anything in its
 * place.
 */
export function emptySource(source: string): 'empty' | 'whitespace' | 'comments' | null {
  if (source === '') return 'empty';
  if (/^\s*$/u.test(source)) return 'whitespace';
  // An unclosed block comment runs to the end, as a compiler reads it.
  const code = source.replace(/\/\*[\s\S]*?(?:\*\/|$)|\/\/[^\n]*/g, ' ');
  return /^\s*$/u.test(code) ? 'comments' : null;
}

/** The words for what `emptySource` found, after a file's name: "is empty", "holds only whitespace", "holds only comments". */
export const EMPTY_SOURCE_WORDS: Record<'empty' | 'whitespace' | 'comments', string> = {
  empty: 'is empty',
  whitespace: 'holds only whitespace',
  comments: 'holds only comments',
};

/**
 * `source` as a viewport may be given it: itself, or for a source of no code (`emptySource`) a line that does not
 * compile and says why (`#error the fragment shader holds only comments`), after the `#version` line of the program's
 * other stage `partner` if it has one (both stages must declare the same version), so the viewport shows that error
 * rather than drawing the package's own shaders in its place (the `shaders` prop keeps them for an empty string).
 */
export function ownSource(source: string, stage: 'vertex' | 'fragment', partner = ''): string {
  const kind = emptySource(source);
  if (kind === null) return source;
  const version = /^\s*(#version[^\n]*)\n/.exec(partner)?.[1];
  return `${version ? `${version}\n` : ''}#error the ${stage} shader ${EMPTY_SOURCE_WORDS[kind]}: no program of yours to draw\n`;
}
