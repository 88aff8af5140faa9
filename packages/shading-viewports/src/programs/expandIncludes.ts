import { problem, type Problem } from '../core/Problem';

// The one `#include "file"` resolution of the package: our shader files (shaderSources.ts), a student's shader body
// (prepareStudentShader.ts) and a hand-in's own files (cli/readSubmissionFile.ts) all put includes in place here, with
// one name rule, one depth limit and one kind of problem. Three's `#include <chunk>` lines are never touched.

/** The longest chain of nested includes followed: a file reached through more includes than this is a problem. */
export const MAX_INCLUDE_DEPTH = 8;

/** An include's name: a relative path of letters, digits, `_`, `-` and `.`, parts joined by `/` (no spaces, no `\`). */
export const INCLUDE_NAME = /^[\w.-]+(?:\/[\w.-]+)*$/;

const INCLUDE_LINE = /^[ \t]*#include[ \t]+"([^"]*)"[ \t]*$/;

/** A file an include names: `id` tells files apart (a loop is the same `id` twice) and is the `from` of its own includes. */
export interface IncludedFile {
  id: string;
  text: string;
}

/** How to expand the includes of a source. */
export interface IncludeOptions {
  /**
   * The file `name` stands for, written in the file `from` (the `id` of the including file, or `self`, or null);
   * undefined when there is none,
   * or a problem (a name that reaches outside a hand-in's folder, say).
   */
  read: (name: string, from: string | null) => IncludedFile | undefined | Problem;
  /** `'problem'` (default): a name `read` does not know is a problem; `'keep'`: its line stays as written. */
  unknown?: 'problem' | 'keep';
  /**
   * When given, each included text goes between `#line` directives: its lines count from 1 in GLSL source string
   * `sourceNumber(file)`, and the line after the include gets its own number back (the source itself is string 0).
   */
  sourceNumber?: (file: IncludedFile) => number;
  /** The source's own file, for `read`'s `from` and to find a loop back to it; default: none. */
  self?: string;
  /** The stage the source is, for the problems. */
  stage?: 'vertex' | 'fragment';
}

/**
 * `source` with each `#include "name"` line replaced by the file it names, nested includes too; or the first problem
 * (kind `include`), placed on the line of `source` whose include leads to it and naming the include at fault: a name
 * that breaks the name rule, a file there is none of, a file that includes itself, or a chain deeper than
 * `MAX_INCLUDE_DEPTH`.
 */
export function expandIncludes(source: string, options: IncludeOptions): { text: string } | { problem: Problem } {
  const failure: { problem: Problem | null; line: number } = { problem: null, line: 0 };
  const fail = (name: string, message: string): null => {
    failure.problem = problem('include', message, { stage: options.stage ?? null, line: failure.line, name });
    return null;
  };

  const expand = (text: string, chain: readonly IncludedFile[], number: number): string | null => {
    const lines = text.split('\n');
    const out: string[] = [];
    for (let index = 0; index < lines.length; index++) {
      const line = lines[index] as string;
      const match = INCLUDE_LINE.exec(line);
      if (!match) {
        out.push(line);
        continue;
      }
      if (chain.length === 0) failure.line = index + 1;
      const name = match[1] as string;
      if (!INCLUDE_NAME.test(name))
        return fail(name, `"${name}" is not an include's name (letters, digits, _, - and . in parts joined by /)`);
      const file = options.read(name, chain.at(-1)?.id ?? options.self ?? null);
      if (file === undefined) {
        if (options.unknown === 'keep') {
          out.push(line);
          continue;
        }
        return fail(name, `unknown include "${name}"`);
      }
      if ('kind' in file) return fail(name, file.message);
      const path = [...(options.self === undefined ? [] : [options.self]), ...chain.map((f) => f.id), file.id].join(
        ' → ',
      );
      if (file.id === options.self || chain.some((f) => f.id === file.id))
        return fail(name, `includes loop back to "${file.id}" (${path})`);
      if (chain.length + 1 > MAX_INCLUDE_DEPTH)
        return fail(name, `includes nested more than ${MAX_INCLUDE_DEPTH} deep (${path})`);
      const sourceNumber = options.sourceNumber?.(file);
      const inner = expand(file.text, [...chain, file], sourceNumber ?? 0);
      if (inner === null) return null;
      if (sourceNumber === undefined) out.push(inner);
      else out.push(`#line 1 ${sourceNumber}`, inner, `#line ${index + 2} ${number}`);
    }
    return out.join('\n');
  };

  const text = expand(source, [], 0);
  return text === null && failure.problem ? { problem: failure.problem } : { text: text ?? source };
}
