// Proves that every ESLint disable comment in the package, the demo, the tests and the benches gives its reason
// (`// eslint-disable-next-line rule -- why`). ESLint itself fails on one that disables nothing (eslint.config.js);
// this test does not check that the reason is true.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = resolve(import.meta.dirname, '../..');
const SKIP = new Set(['node_modules', 'dist', 'fixtures', 'draco', '__screenshots__']);
// Written in two parts so that this file does not hold the comment it looks for.
const DIRECTIVE = new RegExp(`(?://|/\\*)\\s*eslint-${'disable'}[^\\n]*`, 'g');

function scriptFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    if (SKIP.has(name)) return [];
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return scriptFiles(path);
    return /\.(ts|tsx|mts|js|mjs|cjs)$/.test(name) ? [path] : [];
  });
}

/** Each disable comment of `text` that gives no reason after ` -- `. */
function unexplained(text: string): string[] {
  return [...text.matchAll(DIRECTIVE)].map((m) => m[0]).filter((comment) => !/\s--\s+\S/.test(comment));
}

describe('ESLint disable comments', () => {
  it('each give a reason', () => {
    const found = ['packages', 'apps', 'tests', 'bench'].flatMap((top) =>
      scriptFiles(join(ROOT, top)).flatMap((file) =>
        unexplained(readFileSync(file, 'utf8')).map((comment) => `${relative(ROOT, file)}: ${comment}`),
      ),
    );
    expect(found).toEqual([]);
  });
  it('tells a comment with a reason from one without (the check itself)', () => {
    const bare = `x(); // eslint-${'disable'}-line no-console`;
    const reasoned = `// eslint-${'disable'}-next-line no-console -- the CLI prints to the terminal`;
    expect(unexplained(`${bare}\n${reasoned}\n`)).toEqual([bare.slice(5)]);
  });
});
