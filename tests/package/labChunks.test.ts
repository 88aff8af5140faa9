// Proves, through the source maps of the built dist, that `shading-viewports/lab` carries no module of its own copy
// that the main entry's chunks already ship: every source file in dist/lab.js and in the chunks only the lab loads is
// absent from dist/index.js and every chunk it loads (statically or on first use), and the lab takes the component
// from dist/index.js. It reads the dist that `npm run build` made; it says nothing about sizes (tests/bench/size.test.ts).
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const dist = fileURLToPath(new URL('../../packages/shading-viewports/dist/', import.meta.url));

/** The dist files a file loads, itself included: static imports, `import()` and `new URL(…, import.meta.url)` of a .js file. */
function closure(entry: string): Set<string> {
  const files = new Set<string>();
  const queue = [resolve(dist, entry)];
  for (let file = queue.pop(); file !== undefined; file = queue.pop()) {
    if (files.has(file)) continue;
    files.add(file);
    const code = readFileSync(file, 'utf8');
    for (const match of code.matchAll(/\b(?:from|import|new URL)\s*\(?\s*["'`](\.\.?\/[^"'`]+\.js)["'`]/g)) {
      const imported = resolve(dirname(file), match[1]!);
      if (existsSync(imported)) queue.push(imported);
    }
  }
  return files;
}

/** The source files (relative to dist/) that a file's source map names, or null for a file without a map. */
function sourcesOf(file: string): string[] | null {
  if (!existsSync(`${file}.map`)) return null;
  const map = JSON.parse(readFileSync(`${file}.map`, 'utf8')) as { sources: string[]; sourceRoot?: string };
  return map.sources.map((source) => relative(dist, resolve(dirname(file), map.sourceRoot ?? '', source)));
}

const main = closure('index.js');
const labOnly = [...closure('lab.js')].filter((file) => !main.has(file));
const name = (file: string) => relative(dist, file);

describe("dist/lab.js and the main entry's chunks", () => {
  it('the lab loads the main entry itself, and files of its own with source maps', () => {
    expect(closure('lab.js').has(join(dist, 'index.js'))).toBe(true);
    expect(labOnly.map(name)).toContain('lab.js');
    for (const file of labOnly) expect(sourcesOf(file), `${name(file)} has a source map`).not.toBeNull();
    expect(sourcesOf(join(dist, 'lab.js'))).toContain('../src/lab/ShaderLab.tsx');
    expect(sourcesOf(join(dist, 'index.js'))).toContain('../src/ShadingViewports.tsx');
  });

  it('no source file is in both: what the lab shares with the main entry, it imports from its chunks', () => {
    const shipped = new Map<string, string>();
    for (const file of main) for (const source of sourcesOf(file) ?? []) shipped.set(source, name(file));
    const both = labOnly.flatMap((file) =>
      (sourcesOf(file) ?? []).flatMap((source) =>
        shipped.has(source) ? [`${source}: in ${name(file)} and in ${shipped.get(source)}`] : [],
      ),
    );
    expect(both).toEqual([]);
  });
});
