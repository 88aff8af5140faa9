// @ts-check
// Summarises a CDP CPU profile: self time per function and per module, with positions mapped back through the
// bench bundle's source map and, for the package, through dist/index.js.map to packages/shading-viewports/src.
import { relative } from 'node:path';
import { originalPosition } from './sourceMap.mjs';

/**
 * @param {{ nodes: any[], samples: number[], timeDeltas: number[] }} profile
 * @param {(url: string) => string | null} fileOf local path of a script URL, or null
 * @param {string} root repository root, for relative paths
 */
export function summariseProfile(profile, fileOf, root, top = 20) {
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const selfByNode = new Map();
  for (let i = 0; i < profile.samples.length; i++) {
    const id = profile.samples[i];
    selfByNode.set(id, (selfByNode.get(id) ?? 0) + (profile.timeDeltas[i] ?? 0));
  }
  const functions = new Map();
  const modules = new Map();
  let total = 0;
  for (const [id, micros] of selfByNode) {
    const { callFrame } = byId.get(id);
    const ms = micros / 1000;
    total += ms;
    let where = callFrame.url ? callFrame.url.split('/').pop() : '(native)';
    let name = callFrame.functionName || '(anonymous)';
    let module = callFrame.url ? where : name; // (idle), (program), (garbage collector), native calls
    const file = callFrame.url ? fileOf(callFrame.url) : null;
    if (file) {
      const original = originalPosition(file, callFrame.lineNumber, callFrame.columnNumber);
      const path = relative(root, original.source);
      where = `${path}:${original.line + 1}`;
      if (original.name && /^[\w$]{1,3}$/.test(name)) name = `${original.name} (${name})`;
      module = moduleOf(path);
    } else if (!callFrame.url && !/^\(/.test(name)) {
      module = `(native) ${name}`;
    }
    const key = `${name} @ ${where}`;
    functions.set(key, (functions.get(key) ?? 0) + ms);
    modules.set(module, (modules.get(module) ?? 0) + ms);
  }
  const sorted = (map) =>
    [...map]
      .sort((a, b) => b[1] - a[1])
      .slice(0, top)
      .map(([k, ms]) => ({ what: k, ms: Math.round(ms * 10) / 10 }));
  return { totalMs: Math.round(total), functions: sorted(functions), modules: sorted(modules) };
}

/** A package-level name for a source path: node_modules/<pkg>, packages/<pkg>/src, bench, … */
function moduleOf(path) {
  const nm = path.match(/node_modules\/((?:@[^/]+\/)?[^/]+)/);
  if (nm) return nm[1];
  const pkg = path.match(/packages\/([^/]+)\/(src|dist)/);
  if (pkg) return `${pkg[1]} (${pkg[2]})`;
  return path.split('/').slice(0, 2).join('/');
}
