import type { ShaderPair } from './shaderSources';

/** The GLSL version a complete program declares: `#version 300 es`, `#version 100`, or none (GLSL ES 1.00 by the spec). */
export type DeclaredVersion = '300 es' | '100' | null;

/** A shader's `#version` line: its number (0-based) and what it declares. */
interface VersionLine {
  index: number;
  version: string;
}

/**
 * The `#version` directive of a shader, if it has one: the first line that is not blank or a comment (GLSL allows
 * nothing else before it).
 */
export function findVersionLine(source: string): VersionLine | null {
  const lines = source.split('\n');
  let inComment = false;
  for (let index = 0; index < lines.length; index++) {
    let line = lines[index] as string;
    if (inComment) {
      const end = line.indexOf('*/');
      if (end < 0) continue;
      line = line.slice(end + 2);
      inComment = false;
    }
    line = line.replace(/\/\*.*?\*\//g, '').replace(/\/\/.*$/, '');
    const open = line.indexOf('/*');
    if (open >= 0) {
      inComment = true;
      line = line.slice(0, open);
    }
    if (line.trim() === '') continue;
    const match = /^\s*#\s*version\s+(.+?)\s*$/.exec(line);
    return match ? { index, version: (match[1] as string).replace(/\s+/g, ' ') } : null;
  }
  return null;
}

// GLSL ES 1.00 and nothing else: attribute declarations in the vertex stage, gl_FragColor / gl_FragData in the fragment.
const ES1_VERTEX = /^\s*attribute\s/m;
const ES1_FRAGMENT = /\bgl_Frag(?:Color|Data)\b/;

/** How a student program is compiled. */
export type ProgramForm =
  | { complete: false }
  | { complete: true; version: DeclaredVersion; vertexShader: string; fragmentShader: string }
  | { complete: true; error: string };

function blankLine(source: string, index: number): string {
  const lines = source.split('\n');
  lines[index] = '';
  return lines.join('\n');
}

/**
 * Tells a complete program (one written for WebGL as it is: a `#version` line, or GLSL ES 1.00's `attribute` /
 * `gl_FragColor`) from a shader body written for three's `ShaderMaterial` prefix. A complete program is compiled as
 * written: three's `RawShaderMaterial` writes the `#version` line itself (from `glslVersion`), so the program's own
 * line is blanked, which keeps every other line where it was.
 */
export function programForm(pair: ShaderPair): ProgramForm {
  const vertex = findVersionLine(pair.vertexShader);
  const fragment = findVersionLine(pair.fragmentShader);
  const es1 = ES1_VERTEX.test(pair.vertexShader) || ES1_FRAGMENT.test(pair.fragmentShader);
  if (!vertex && !fragment && !es1) return { complete: false };
  const name = (v: VersionLine | null) => (v ? `#version ${v.version}` : 'no #version line (GLSL ES 1.00)');
  if ((vertex?.version ?? null) !== (fragment?.version ?? null)) {
    return {
      complete: true,
      error: `the vertex shader has ${name(vertex)} but the fragment shader has ${name(fragment)}; both stages must be the same GLSL version`,
    };
  }
  const declared = vertex?.version ?? null;
  if (declared !== null && declared !== '300 es' && declared !== '100') {
    return {
      complete: true,
      error: `#version ${declared} is not a WebGL version; write #version 300 es (GLSL ES 3.00) or #version 100 (GLSL ES 1.00)`,
    };
  }
  return {
    complete: true,
    version: declared,
    vertexShader: vertex ? blankLine(pair.vertexShader, vertex.index) : pair.vertexShader,
    fragmentShader: fragment ? blankLine(pair.fragmentShader, fragment.index) : pair.fragmentShader,
  };
}
