// Proves the registry of mesh formats and the docs agree: each entry's docs row is a row of docs/meshes.md's "File
// formats" table and every row there is an entry's, the README's `format` prop row lists exactly the registry's names,
// and the several-files row lists every extension; plus the content tests' order. It does NOT parse any file (see
// formats.test.ts).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { MESH_FORMATS } from '../../../packages/shading-viewports/src/mesh/formats/meshFormats';
import { JSON_STEP } from '../../../packages/shading-viewports/src/mesh/formats/jsonStep';
import type { MeshFormatEntry } from '../../../packages/shading-viewports/src/mesh/formats/MeshFormatEntry';

const formats: readonly MeshFormatEntry[] = MESH_FORMATS;
const meshesDoc = readFileSync(new URL('../../../docs/meshes.md', import.meta.url), 'utf8');
const readme = readFileSync(new URL('../../../README.md', import.meta.url), 'utf8');

/** The body rows of the first table after `heading`, as written. */
function tableRows(markdown: string, heading: string): string[] {
  const section = markdown.slice(markdown.indexOf(heading));
  const lines = section.split('\n');
  const start = lines.findIndex((line) => line.startsWith('|'));
  const rows: string[] = [];
  for (const line of lines.slice(start + 2)) {
    if (!line.startsWith('|')) break;
    rows.push(line);
  }
  return rows;
}

describe('mesh format registry', () => {
  it("gives docs/meshes.md's File formats table, row for row (formats that share a row give the same one)", () => {
    const rows = [...new Set(formats.map(({ docs }) => `| ${docs.format} | ${docs.readBy} | ${docs.notes} |`))];
    expect(tableRows(meshesDoc, '## File formats')).toEqual(rows);
  });

  it("gives the README's `format` prop row its type: the registry's names, in order", () => {
    const row = readme.split('\n').find((line) => line.startsWith('| `format` |'));
    expect(row, 'README props table has a `format` row').toBeDefined();
    const type = (row ?? '').split(/(?<!\\)\|/)[2]?.trim();
    expect(type).toBe(`\`${formats.map(({ name }) => `'${name}'`).join(' \\| ')}\``);
  });

  it("names every extension in docs/meshes.md's row of several files", () => {
    const row = tableRows(meshesDoc, '## What `mesh` takes').find((line) => line.startsWith('| several files'));
    const named = [...(row ?? '').matchAll(/`\.([a-z0-9]+)`/g)].map((m) => m[1]);
    expect(new Set(named)).toEqual(
      new Set([...formats.flatMap(({ extensions }) => extensions), ...JSON_STEP.extensions]),
    );
  });

  it('tries the content tests in the order they always had: glb, binary STL, PLY, JSON, ASCII STL, OBJ', () => {
    const tests = [
      ...formats.flatMap((f) => f.sniffs.map((s) => ({ order: s.order, name: f.name }))),
      { order: JSON_STEP.sniff.order, name: 'json' },
    ];
    // A new format's tests may go anywhere among these; these keep their order.
    const known = ['glb', 'stl', 'ply', 'json', 'obj'];
    expect(
      tests
        .sort((a, b) => a.order - b.order)
        .map((t) => t.name)
        .filter((name) => known.includes(name)),
    ).toEqual(['glb', 'stl', 'ply', 'json', 'stl', 'obj']);
    expect(new Set(tests.map((t) => t.order)).size, 'no two tests share a place').toBe(tests.length);
  });
});
