// Proves the layout rules docs/architecture.md states, by reading the imports of every source file: no import cycle
// anywhere in src/, between files or between its top folders (transitive, type-only and dynamic imports counted), the
// React-free folders import no React (nor r3f, leva or react-dom), the reference renderer imports only the models, the
// props and the mesh loaders, component/ holds hooks only, lab/ reaches nothing of cli/ and grading/ nothing of React
// or Node (however deep), src/ itself holds at most 8 files, and every file is as Prettier writes it and at most 300
// lines long (one measured exception). It does not check what the code does.
import { execFileSync } from 'node:child_process';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { folderCycles, importCycles, importGraph } from './importCycles';

const SRC = resolve(import.meta.dirname, '../../packages/shading-viewports/src');

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return sourceFiles(path);
    return /\.(ts|tsx)$/.test(name) ? [path] : [];
  });
}

/** Each import specifier of a file: bare names as written, relative ones as the folder of src/ they land in. */
function importsOf(file: string): { bare: string[]; folders: string[] } {
  const text = readFileSync(file, 'utf8');
  const specifiers = [...text.matchAll(/(?:from|import)\s*\(?\s*['"]([^'"]+)['"]/g)].map((m) => m[1] as string);
  const bare = specifiers.filter((s) => !s.startsWith('.'));
  const folders = specifiers
    .filter((s) => s.startsWith('.') && !s.includes('.glsl'))
    .map((s) => relative(SRC, resolve(dirname(file), s)).split('/')[0] as string);
  return { bare, folders };
}

const PRETTIER = createRequire(import.meta.url).resolve('prettier/bin/prettier.cjs');

/** The files under `dir` that Prettier would write otherwise (its --check, with its content cache). */
function unformatted(dir: string): string[] {
  try {
    // Run from the root with a relative path, as `npm run lint` runs it, so that the two share the cache's entries.
    const root = resolve(SRC, '../../..');
    execFileSync(
      process.execPath,
      [PRETTIER, '--check', '--cache', '--cache-strategy', 'content', relative(root, dir)],
      {
        cwd: root,
        encoding: 'utf8',
        stdio: ['ignore', 'pipe', 'pipe'],
      },
    );
    return [];
  } catch (error) {
    const { stderr, stdout } = error as { stderr?: string; stdout?: string };
    const files = `${stdout ?? ''}${stderr ?? ''}`.match(/^\[warn\] (?!Code style).+$/gm) ?? [];
    return files.length > 0 ? files : [String(error)];
  }
}

const REACT = /^(react|react-dom|@react-three\/fiber|leva)($|\/)/;

describe('source layout', () => {
  it('has no import cycle in src/, however long', () => {
    const cycles = importCycles(importGraph(SRC, sourceFiles(SRC)));
    expect(cycles.map((cycle) => cycle.join(' → '))).toEqual([]);
  });
  it('has no import cycle between the folders of src/ (a file at its top counts as a folder of its own)', () => {
    expect(folderCycles(importGraph(SRC, sourceFiles(SRC)))).toEqual([]);
  });
  it('finds a cycle between two folders made by files that form no cycle, and none in a chain (the check itself)', () => {
    const graph = new Map([
      ['core/a.ts', ['models/b.ts']],
      ['models/c.ts', ['core/d.ts']],
      ['models/b.ts', []],
      ['core/d.ts', []],
      ['index.ts', ['core/a.ts']],
    ]);
    expect(importCycles(graph)).toEqual([]);
    expect(folderCycles(graph)).toEqual(['core (core/a.ts → models/b.ts) → models (models/c.ts → core/d.ts) → core']);
    graph.set('models/c.ts', []);
    expect(folderCycles(graph)).toEqual([]);
  });
  it('finds a cycle of three files, and none in a chain (the check itself)', () => {
    expect(
      importCycles(
        new Map([
          ['a', ['b']],
          ['b', ['c']],
          ['c', ['a']],
          ['d', ['a']],
        ]),
      ),
    ).toEqual([['a', 'b', 'c', 'a']]);
    expect(
      importCycles(
        new Map([
          ['a', ['b']],
          ['b', ['c']],
          ['c', []],
        ]),
      ),
    ).toEqual([]);
  });
  it('keeps only hooks in component/ (one use… file each)', () => {
    const files = readdirSync(join(SRC, 'component'));
    expect(files.filter((name) => !/^use[A-Z]\w*\.tsx?$/.test(name))).toEqual([]);
  });
  it('keeps core/, models/, props/, mesh/ and reference/ free of React', () => {
    for (const folder of ['core', 'models', 'props', 'mesh', 'reference']) {
      for (const file of sourceFiles(join(SRC, folder))) {
        expect(
          importsOf(file).bare.filter((s) => REACT.test(s)),
          relative(SRC, file),
        ).toEqual([]);
      }
    }
  });
  it('lets reference/ import only core/, models/, props/, mesh/ and itself', () => {
    for (const file of sourceFiles(join(SRC, 'reference'))) {
      const outside = importsOf(file).folders.filter(
        (f) => !['core', 'models', 'props', 'mesh', 'reference'].includes(f),
      );
      expect(outside, relative(SRC, file)).toEqual([]);
    }
  });
  /** Every file of src/ that `entries` reach through imports, themselves included (relative to src/). */
  const reached = (entries: readonly string[]): Set<string> => {
    const graph = importGraph(SRC, sourceFiles(SRC));
    const seen = new Set<string>();
    const visit = (file: string) => {
      if (seen.has(file)) return;
      seen.add(file);
      for (const next of graph.get(file) ?? []) visit(next);
    };
    entries.forEach(visit);
    return seen;
  };
  const filesOf = (folder: string) => sourceFiles(join(SRC, folder)).map((file) => relative(SRC, file));
  it('lets lab/ reach nothing of cli/, however deep (and the check finds cli/ from the CLI entry)', () => {
    expect([...reached(filesOf('lab'))].filter((file) => file.startsWith('cli/'))).toEqual([]);
    expect([...reached(['cli/bin.ts'])]).toContain('cli/gradingConfig.ts');
  });
  it("keeps grading/ free of React and of node: modules, however deep (and the check finds the CLI's node:fs)", () => {
    const bareOf = (files: Iterable<string>) => [...files].flatMap((file) => importsOf(join(SRC, file)).bare);
    const banned = (s: string) => REACT.test(s) || s.startsWith('node:');
    expect(bareOf(reached(filesOf('grading'))).filter(banned)).toEqual([]);
    expect(bareOf(reached(['cli/gradeSubmission.ts']))).toContain('node:fs');
  });
  it('has at most 8 source files directly in src/, Prettier-formatted, none over 300 lines but the measured hot loop', () => {
    const top = readdirSync(SRC).filter((name) => statSync(join(SRC, name)).isFile());
    expect(top.length, top.join(', ')).toBeLessThanOrEqual(8);
    // Lines are counted as Prettier writes them: a file it would write otherwise fails here. Its cache (the one
    // `npm run lint` fills, first in npm test) makes this check quick for files it has seen formatted.
    expect(unformatted(SRC)).toEqual([]);
    // The course-JSON reader's one pass over the bytes: 403 lines at 120 columns.
    const limits: Record<string, number> = { 'mesh/formats/courseJson/readCourseJsonBytes.ts': 410 };
    const over = sourceFiles(SRC)
      .map((file) => ({ name: relative(SRC, file), lines: readFileSync(file, 'utf8').split('\n').length - 1 }))
      .filter(({ name, lines }) => lines > (limits[name] ?? 300))
      .map(({ name, lines }) => `${name}: ${lines} lines`);
    expect(over).toEqual([]);
  });
});
