// Proves that the uniforms the prop table declares and the uniforms the GLSL files declare are the same set, with the
// same types, that every model's programs hold them all, that the README's table is the table's, and that no uniform
// name appears in src/ outside its prop's entry. It does not prove that the shaders compile (the Playwright suite does).
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { MODEL_REGISTRY } from '../../packages/shading-viewports/src/models/shadingModels';
import { INCLUDES, resolveIncludes } from '../../packages/shading-viewports/src/programs/shaderSources';
import { PROP_TABLE } from '../../packages/shading-viewports/src/props/propTable';
import { UNIFORM_TABLE } from '../../packages/shading-viewports/src/props/uniformTable';
import { createShadingStore } from '../../packages/shading-viewports/src/store/createShadingStore';
import {
  createShadingUniforms,
  writeShadingUniforms,
} from '../../packages/shading-viewports/src/store/shadingUniforms';

const SHADERS = join(import.meta.dirname, '../../shaders');
const files = readdirSync(SHADERS).filter((name) => name.endsWith('.glsl'));
const sources = Object.fromEntries(files.map((name) => [name, readFileSync(join(SHADERS, name), 'utf8')]));

/** `uniform <type> <name>;` declarations, comments stripped. */
function declaredUniforms(source: string): Map<string, string> {
  const code = source.replace(/\/\/.*$/gm, '').replace(/\/\*[\s\S]*?\*\//g, '');
  const found = new Map<string, string>();
  for (const match of code.matchAll(/^\s*uniform\s+(?:(?:lowp|mediump|highp)\s+)?(\w+)\s+(\w+)\s*;/gm)) {
    found.set(match[2] as string, match[1] as string);
  }
  return found;
}

describe('uniform table', () => {
  const declared = new Map<string, string>();
  for (const source of Object.values(sources))
    for (const [name, type] of declaredUniforms(source)) declared.set(name, type);

  it('lists every uniform the GLSL files declare, with its type', () => {
    for (const [name, type] of declared) {
      const row = UNIFORM_TABLE.find((r) => r.name === name);
      expect(row, `uniform ${name} is declared in shaders/ but missing from UNIFORM_TABLE`).toBeDefined();
      expect(row?.type, `type of ${name}`).toBe(type);
    }
  });

  it('has no row that no shader declares', () => {
    for (const row of UNIFORM_TABLE)
      expect(declared.has(row.name), `${row.name} is in UNIFORM_TABLE but declared in no shader`).toBe(true);
  });

  it('names uniforms u + camelCase and never redeclares what three injects', () => {
    for (const name of declared.keys()) expect(name).toMatch(/^u[A-Z][A-Za-z0-9]*$/);
    for (const source of Object.values(sources)) {
      expect(source).not.toMatch(
        /^\s*uniform\s+\w+\s+(modelViewMatrix|projectionMatrix|normalMatrix|viewMatrix|modelMatrix)\b/m,
      );
      expect(source).not.toMatch(/^\s*in\s+\w+\s+(position|normal|uv)\s*;/m);
    }
  });

  it('every model of the registry gets every uniform in its resolved programs', () => {
    for (const entry of MODEL_REGISTRY) {
      const used = [entry.vertex, entry.fragment]
        .map((file) => resolveIncludes(sources[file] as string, INCLUDES))
        .join('\n');
      expect(used).not.toMatch(/#include\s+"/);
      for (const row of UNIFORM_TABLE)
        expect(used, `${entry.name} lacks ${row.name}`).toContain(`uniform ${row.type} ${row.name};`);
    }
  });

  it('takes each default from its prop, and writes each uniform from the store', () => {
    expect(UNIFORM_TABLE.find((row) => row.name === 'uLightPosition')?.default).toEqual([3, 4, 5]);
    expect(UNIFORM_TABLE.find((row) => row.name === 'uShininess')?.default).toBe(51.2);
    const store = createShadingStore();
    store.change({
      light: PROP_TABLE.light.resolve({ position: [-1, 2, 7], color: '#ff0000' }, []),
      pointSize: 9,
      material: PROP_TABLE.material.resolve('ruby', []),
    });
    const uniforms = createShadingUniforms();
    writeShadingUniforms(uniforms, store.getState());
    expect(uniforms.uLightPosition?.value).toMatchObject({ x: -1, y: 2, z: 7 });
    expect(uniforms.uLightColor?.value).toMatchObject({ x: 1, y: 0, z: 0 });
    expect(uniforms.uPointSize?.value).toBe(9);
    expect(uniforms.uShininess?.value).toBe(76.8);
    expect(uniforms.uAmbient?.value).toMatchObject({ x: 0.1745, y: 0.01175, z: 0.01175 });
  });

  it('is the table the README shows', () => {
    const readme = readFileSync(join(import.meta.dirname, '../../README.md'), 'utf8');
    const section = readme.slice(
      readme.indexOf('## Uniforms and controls'),
      readme.indexOf('\n## ', readme.indexOf('## Uniforms and controls') + 5),
    );
    const rows = [...section.matchAll(/^\| `(u\w+)` \| `(\w+)` \| [^|]+ \| ([^|]+) \|/gm)].map((m) => [
      m[1],
      m[2],
      (m[3] as string).trim(),
    ]);
    expect(rows).toEqual(UNIFORM_TABLE.map((row) => [row.name, row.type, row.control]));
  });

  it('names each uniform in src/ only in the file of its prop entry', () => {
    const src = join(import.meta.dirname, '../../packages/shading-viewports/src');
    const files = (readdirSync(src, { recursive: true }) as string[]).filter((name) => /\.tsx?$/.test(name));
    for (const row of UNIFORM_TABLE) {
      const naming = files.filter((name) =>
        new RegExp(`\\b${row.name}\\b`).test(readFileSync(join(src, name), 'utf8')),
      );
      expect(naming, row.name).toHaveLength(1);
      expect(
        ['props/propTable.ts', 'props/storeProps.ts', 'props/lightProp.ts', 'props/materialProp.ts'],
        row.name,
      ).toContain(naming[0]);
    }
  });

  it('fails loudly on an unknown include', () => {
    expect(() => resolveIncludes('#include "missing.glsl"', {})).toThrow(/missing\.glsl/);
  });
});
