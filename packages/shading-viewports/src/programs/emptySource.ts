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
