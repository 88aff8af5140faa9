// The import graph of a source tree, read with TypeScript's own pre-processor (static, dynamic and type-only imports,
// re-exports), and the cycles in it. Used by layout.test.ts; its own test feeds it a graph with a known cycle.
import { existsSync, readFileSync, statSync } from 'node:fs';
import { dirname, relative, resolve } from 'node:path';
import ts from 'typescript';

/** Each file (relative to `root`) → the files of the tree it imports. */
export function importGraph(root: string, files: readonly string[]): Map<string, string[]> {
  const graph = new Map<string, string[]>();
  for (const file of files) {
    const { importedFiles } = ts.preProcessFile(readFileSync(file, 'utf8'), true, true);
    const targets = importedFiles
      .map((imported) => imported.fileName)
      .filter((name) => name.startsWith('.') && !/\.(glsl|json)(\?|$)|\?/.test(name))
      .map((name) => resolveSource(resolve(dirname(file), name)))
      .filter((target): target is string => target !== null)
      .map((target) => relative(root, target));
    graph.set(relative(root, file), [...new Set(targets)]);
  }
  return graph;
}

function resolveSource(base: string): string | null {
  for (const candidate of [base, `${base}.ts`, `${base}.tsx`, `${base}/index.ts`]) {
    if (existsSync(candidate) && statSync(candidate).isFile()) return candidate;
  }
  return null;
}

/** Every cycle of the graph, one per strongly connected component of more than one file (or a file importing itself), as a path a → b → … → a. */
export function importCycles(graph: ReadonlyMap<string, readonly string[]>): string[][] {
  const index = new Map<string, number>();
  const low = new Map<string, number>();
  const stack: string[] = [];
  const onStack = new Set<string>();
  const cycles: string[][] = [];
  let counter = 0;
  const visit = (node: string) => {
    index.set(node, counter);
    low.set(node, counter++);
    stack.push(node);
    onStack.add(node);
    for (const next of graph.get(node) ?? []) {
      if (!index.has(next)) {
        visit(next);
        low.set(node, Math.min(low.get(node)!, low.get(next)!));
      } else if (onStack.has(next)) low.set(node, Math.min(low.get(node)!, index.get(next)!));
    }
    if (low.get(node) !== index.get(node)) return;
    const component: string[] = [];
    let member: string;
    do {
      member = stack.pop()!;
      onStack.delete(member);
      component.push(member);
    } while (member !== node);
    if (component.length > 1 || (graph.get(node) ?? []).includes(node))
      cycles.push(pathThrough(graph, new Set(component), node));
  };
  for (const node of graph.keys()) if (!index.has(node)) visit(node);
  return cycles;
}

/** One cycle inside a strongly connected component, found by a breadth-first walk from `start` back to it. */
function pathThrough(
  graph: ReadonlyMap<string, readonly string[]>,
  component: ReadonlySet<string>,
  start: string,
): string[] {
  const from = new Map<string, string>();
  const queue = [start];
  while (queue.length > 0) {
    const node = queue.shift()!;
    for (const next of graph.get(node) ?? []) {
      if (!component.has(next)) continue;
      if (next === start) {
        const path = [start];
        for (let at: string | undefined = node; at !== undefined && at !== start; at = from.get(at))
          path.splice(1, 0, at);
        return [...path, start];
      }
      if (!from.has(next)) {
        from.set(next, node);
        queue.push(next);
      }
    }
  }
  return [start, start];
}

/** The folder of `file` (a path relative to the tree's root) that the folder graph counts: its top folder, or the file itself at the top. */
export function topFolder(file: string): string {
  const slash = file.indexOf('/');
  return slash < 0 ? file : file.slice(0, slash);
}

/** The graph of the tree's top folders: folder → the other top folders its files import, each with one file import that makes the edge. */
export function folderGraph(graph: ReadonlyMap<string, readonly string[]>): Map<string, Map<string, string>> {
  const folders = new Map<string, Map<string, string>>();
  for (const [file, targets] of graph) {
    const from = topFolder(file);
    const edges = folders.get(from) ?? new Map<string, string>();
    folders.set(from, edges);
    for (const target of targets) {
      const to = topFolder(target);
      if (to !== from && !edges.has(to)) edges.set(to, `${file} → ${target}`);
    }
  }
  return folders;
}

/** Every cycle between top folders, each written with the file imports that make it: `a (a/x.ts → b/y.ts) → b (…) → a`. */
export function folderCycles(graph: ReadonlyMap<string, readonly string[]>): string[] {
  const folders = folderGraph(graph);
  const plain = new Map([...folders].map(([folder, edges]) => [folder, [...edges.keys()]]));
  return importCycles(plain).map((cycle) =>
    cycle
      .map((folder, i) => {
        const next = cycle[i + 1];
        return next === undefined ? folder : `${folder} (${folders.get(folder)!.get(next)})`;
      })
      .join(' → '),
  );
}
