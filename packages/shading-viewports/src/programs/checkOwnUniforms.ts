// A model's own uniforms against its GLSL: each declared uniform must be declared by the program's text, in the same
// type and count; a linked program's active uniform of one of those names must have that type and size. Each
// mismatch is a binding problem named after the uniform (a SHADER_BINDING error in the model's viewport).
import type { UniformDeclaration } from '../models/ModelDefinition';
import { problem, type Problem } from '../core/Problem';
import type { ShaderPair } from '../props/shadersProp';
import { PROVIDED_UNIFORMS } from './checkBindings';

const DECLARATION = /\buniform\s+(?:(?:lowp|mediump|highp)\s+)?(\w+)\s+(\w+)\s*(?:\[\s*(\d+)\s*\])?\s*;/g;

function written(declaration: UniformDeclaration): string {
  return `${declaration.type} ${declaration.name}${declaration.count === undefined ? '' : `[${declaration.count}]`}`;
}

/** What the program's text declares of the model's own uniforms, against the model's declarations. */
export function checkOwnDeclarations(
  label: string,
  declarations: readonly UniformDeclaration[],
  sources: ShaderPair,
): Problem[] {
  const found = new Map<string, { type: string; count: number | undefined }>();
  for (const source of [sources.vertexShader, sources.fragmentShader])
    for (const match of source.replace(/\/\/[^\n]*|\/\*[\s\S]*?\*\//g, '').matchAll(DECLARATION))
      found.set(match[2] as string, { type: match[1] as string, count: match[3] ? Number(match[3]) : undefined });
  const problems: Problem[] = [];
  for (const declaration of declarations) {
    const glsl = found.get(declaration.name);
    // three writes these into every program itself, after the material's uniforms: the model's value would be lost.
    if (PROVIDED_UNIFORMS[declaration.name]?.by === 'three')
      problems.push(
        problem(
          'binding',
          `${label} declares the uniform ${declaration.name}, which three writes itself; name it otherwise`,
          {
            name: declaration.name,
          },
        ),
      );
    else if (!glsl)
      problems.push(
        problem(
          'binding',
          `${label} declares the uniform ${written(declaration)}, which its GLSL does not declare: add "uniform ${written(declaration)};"`,
          { name: declaration.name },
        ),
      );
    else if (glsl.type !== declaration.type || glsl.count !== declaration.count)
      problems.push(
        problem(
          'binding',
          `uniform ${glsl.type} ${declaration.name}${glsl.count === undefined ? '' : `[${glsl.count}]`}: ${label} declares it as ${written(declaration)}; declare it so in the GLSL`,
          { name: declaration.name },
        ),
      );
  }
  return problems;
}
