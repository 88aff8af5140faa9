import type { Problem } from '../core/Problem';

/** The storage qualifiers of what a program's interface declares: its attributes and uniforms. */
const INTERFACE = ['in', 'attribute', 'uniform'];

/**
 * The line (1-based) of `source` that declares `name` with one of `qualifiers` (default: as an attribute, `in` or
 * uniform); 0 when none does.
 */
export function declarationLine(source: string, name: string, qualifiers: readonly string[] = INTERFACE): number {
  const escaped = name.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
  const declares = new RegExp(
    `^\\s*(?:layout\\s*\\([^)]*\\)\\s*)?(?:(?:flat|smooth|centroid|invariant)\\s+)*` +
      `(?:${qualifiers.join('|')})\\b[^;]*\\b${escaped}\\b`,
  );
  return source.split('\n').findIndex((line) => declares.test(line)) + 1;
}

/**
 * The problems, each placed on the line that declares the name it is about in `sources` (the student's own text,
 * the vertex stage first); a problem already placed, or whose name neither stage declares, is kept as it is.
 */
export function placeByName(
  problems: readonly Problem[],
  sources: { vertexShader: string; fragmentShader: string },
): Problem[] {
  return problems.map((found) => {
    if (found.line !== null || found.name === null) return found;
    for (const stage of ['vertex', 'fragment'] as const) {
      const line = declarationLine(stage === 'vertex' ? sources.vertexShader : sources.fragmentShader, found.name);
      if (line > 0) return { ...found, stage, line };
    }
    return found;
  });
}
