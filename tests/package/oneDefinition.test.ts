// Proves that Chromium's flags are written once (src/cli/chromiumFlags.ts), where the CLI, Playwright's config and the
// benches read them, and that the bounding-box loop of the mesh code is written once (mesh/build/positionBounds.ts).
// It reads the sources for a flag and for the loop's opening; it does not launch a browser.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { CHROMIUM_ARGS } from '../../packages/shading-viewports/src/cli/chromiumFlags';

const ROOT = resolve(import.meta.dirname, '../..');
const SKIP = new Set(['node_modules', 'dist', 'fixtures', '__screenshots__']);

function scriptFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    if (SKIP.has(name)) return [];
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return scriptFiles(path);
    return /\.(ts|tsx|mts|js|mjs|cjs)$/.test(name) ? [path] : [];
  });
}

const files = ['packages', 'apps', 'tests', 'bench', 'playwright.config.ts'].flatMap((top) => {
  const path = join(ROOT, top);
  return statSync(path).isDirectory() ? scriptFiles(path) : [path];
});
// This file names what it looks for, so it is left out.
const holding = (pattern: RegExp) =>
  files
    .filter((file) => file !== import.meta.filename)
    .filter((file) => pattern.test(readFileSync(file, 'utf8')))
    .map((file) => relative(ROOT, file));

describe('one definition', () => {
  it("of Chromium's flags: only src/cli/chromiumFlags.ts writes them", () => {
    expect(CHROMIUM_ARGS[0]).toBe('--use-angle=swiftshader');
    expect(holding(/['"`]--enable-unsafe-swiftshader['"`]/)).toEqual([
      'packages/shading-viewports/src/cli/chromiumFlags.ts',
    ]);
  });
  it('of the bounding box of positions: only mesh/build/positionBounds.ts starts a min/max loop over them', () => {
    expect(holding(/let minX = Infinity/)).toEqual(['packages/shading-viewports/src/mesh/build/positionBounds.ts']);
  });
});
