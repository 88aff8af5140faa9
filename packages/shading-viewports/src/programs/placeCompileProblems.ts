import { problem, type Problem } from '../core/Problem';
import type { ShaderPair } from '../props/shadersProp';

// Where a driver's problems go in the student's text. The driver says where it stopped, which is not always where the
// mistake is: a missing ';' is reported at the next token, on the next statement; a link error names a varying but no
// line. These place each problem where the student reads it, from the student's text and the names the log gives.

type Stage = 'vertex' | 'fragment';
const textOf = (sources: ShaderPair, stage: Stage) =>
  stage === 'vertex' ? sources.vertexShader : sources.fragmentShader;

/** A line of code without its `//` comment, trimmed. */
const code = (line: string) => line.replace(/\/\/.*$/, '').trim();

/**
 * A syntax error reported at the token that starts its line (ANGLE: `'vec3' : syntax error` for a `;` missing at the
 * end of the line before) is moved to the last line of code before it, when that line does not end a statement or a
 * block; `reportedLine` keeps the driver's line, and the sentence says both. Other problems are kept as they are.
 */
export function placeSyntaxErrors(problems: readonly Problem[], sources: ShaderPair): Problem[] {
  return problems.map((found) => {
    const token = /^'([^']+)' : syntax error/.exec(found.message)?.[1];
    if (found.kind !== 'compile' || !token || found.stage === null || found.line === null) return found;
    const lines = textOf(sources, found.stage).split('\n');
    if (!code(lines[found.line - 1] ?? '').startsWith(token)) return found;
    let before = found.line - 1;
    while (before > 0 && code(lines[before - 1] ?? '') === '') before--;
    const ended = /[;{}]$/.test(code(lines[before - 1] ?? ';')) || /^#/.test(code(lines[before - 1] ?? ''));
    if (before === 0 || ended) return found;
    return {
      ...found,
      line: before,
      reportedLine: found.line,
      message: `${found.message}: the driver stopped at '${token}' on line ${found.line}; the statement that ends here is unfinished (a missing ';'?)`,
    };
  });
}

/** What a stage declares with one of `qualifiers` (`out`, `in`, `varying`, `uniform`): each name and its line. */
export function declarations(source: string, qualifiers: readonly string[]): { name: string; line: number }[] {
  const declares = new RegExp(
    `^(?:layout\\s*\\([^)]*\\)\\s*)?(?:(?:flat|smooth|centroid|invariant)\\s+)*(?:${qualifiers.join('|')})\\s+` +
      `(?:(?:highp|mediump|lowp)\\s+)?\\w+\\s+([^;]+);`,
  );
  return source.split('\n').flatMap((text, index) => {
    const names = declares.exec(code(text))?.[1];
    if (!names) return [];
    return names.split(',').map((name) => ({ name: name.replace(/[[=].*$/, '').trim(), line: index + 1 }));
  });
}

const VARYINGS: Record<Stage, string[]> = { vertex: ['out', 'varying'], fragment: ['in', 'varying'] };

/**
 * The problems of a link error, each on a declaration: every varying or uniform the log names, in each stage that
 * declares it; and when a named varying is declared in one stage only, the other stage's varyings that the first
 * lacks (the same varying under another name, most likely). With no name found, one problem without a line.
 */
export function linkProblems(log: string, sources: ShaderPair): Problem[] {
  const entries = log
    .split('\n')
    .map((entry) => entry.trim())
    .filter((entry) => entry !== '');
  const declared = (stage: Stage, qualifiers: readonly string[]) => declarations(textOf(sources, stage), qualifiers);
  const varyings = { vertex: declared('vertex', VARYINGS.vertex), fragment: declared('fragment', VARYINGS.fragment) };
  const problems: Problem[] = [];
  const mark = (stage: Stage, name: string, line: number, message: string) => {
    if (!problems.some((p) => p.stage === stage && p.line === line))
      problems.push(problem('link', message, { stage, line, name }));
  };
  const lonely = new Set<Stage>();
  for (const entry of entries) {
    const words = new Set(entry.match(/[A-Za-z_]\w*/g) ?? []);
    for (const stage of ['vertex', 'fragment'] as const)
      for (const { name, line } of declared(stage, [...VARYINGS[stage], 'uniform']))
        if (words.has(name)) mark(stage, name, line, entry);
    for (const stage of ['vertex', 'fragment'] as const) {
      const other = stage === 'vertex' ? 'fragment' : 'vertex';
      if (varyings[stage].some((v) => words.has(v.name) && !varyings[other].some((o) => o.name === v.name)))
        lonely.add(stage);
    }
  }
  for (const stage of lonely) {
    const other: Stage = stage === 'vertex' ? 'fragment' : 'vertex';
    const role =
      other === 'vertex'
        ? 'the vertex shader writes it, and no fragment input has its name'
        : 'the fragment shader reads it, and no vertex output has its name';
    for (const { name, line } of varyings[other].filter((v) => !varyings[stage].some((s) => s.name === v.name)))
      mark(other, name, line, `${name}: ${role} (the same varying under another name?); ${entries[0] ?? ''}`);
  }
  return problems.length > 0 ? problems : [problem('link', entries.join('\n'))];
}

/** The same problem said twice (a driver repeats a warning once per use) is kept once. */
export function withoutRepeats(problems: readonly Problem[]): Problem[] {
  const seen = new Set<string>();
  return problems.filter((p) => {
    const key = `${p.stage}:${p.line}:${p.severity}:${p.message}`;
    if (seen.has(key)) return false;
    seen.add(key);
    return true;
  });
}
