// Proves that the uniform table in TypeScript and the uniforms the GLSL files declare are the same set, with the same
// types, and that our includes resolve. It does not prove that the shaders compile (the Playwright suite does).
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { UNIFORM_TABLE } from '../../packages/shading-viewports/src/core/uniformTable';
import { resolveIncludes } from '../../packages/shading-viewports/src/programs/shaderSources';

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
  for (const source of Object.values(sources)) for (const [name, type] of declaredUniforms(source)) declared.set(name, type);

  it('lists every uniform the GLSL files declare, with its type', () => {
    for (const [name, type] of declared) {
      const row = UNIFORM_TABLE.find((r) => r.name === name);
      expect(row, `uniform ${name} is declared in shaders/ but missing from UNIFORM_TABLE`).toBeDefined();
      expect(row?.type, `type of ${name}`).toBe(type);
    }
  });

  it('has no row that no shader declares', () => {
    for (const row of UNIFORM_TABLE) expect(declared.has(row.name), `${row.name} is in UNIFORM_TABLE but declared in no shader`).toBe(true);
  });

  it('names uniforms u + camelCase and never redeclares what three injects', () => {
    for (const name of declared.keys()) expect(name).toMatch(/^u[A-Z][A-Za-z0-9]*$/);
    for (const source of Object.values(sources)) {
      expect(source).not.toMatch(/^\s*uniform\s+\w+\s+(modelViewMatrix|projectionMatrix|normalMatrix|viewMatrix|modelMatrix)\b/m);
      expect(source).not.toMatch(/^\s*in\s+\w+\s+(position|normal|uv)\s*;/m);
    }
  });

  it('every uniform a model uses ends up in its resolved shaders', () => {
    for (const model of ['flat', 'gouraud', 'phong']) {
      const stages = ['vert', 'frag'].map((stage) => resolveIncludes(sources[`${model}.${stage}.glsl`] as string, {
        'lighting.glsl': sources['lighting.glsl'] as string,
        'light.glsl': sources['light.glsl'] as string,
        'normal.glsl': sources['normal.glsl'] as string,
        'point.glsl': sources['point.glsl'] as string,
      }));
      const used = stages.join('\n');
      expect(used).not.toMatch(/#include\s+"/);
      for (const row of UNIFORM_TABLE) expect(used, `${model} lacks ${row.name}`).toContain(`uniform ${row.type} ${row.name};`);
    }
  });

  it('fails loudly on an unknown include', () => {
    expect(() => resolveIncludes('#include "missing.glsl"', {})).toThrow(/missing\.glsl/);
  });
});
