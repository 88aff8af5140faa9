// The uniform objects of a model's own uniforms in one material, and their writer: three uploads a number for a
// float, int or bool, a Vector2/3/4 for a vector, and an array of those for a fixed-size array (`count`).
import { Vector2, Vector3, Vector4, type IUniform } from 'three';
import type { OwnUniformScalar, OwnUniformValue, UniformDeclaration } from '../models/ModelDefinition';

type Held = number | boolean | Vector2 | Vector3 | Vector4;

function made(declaration: UniformDeclaration): Held {
  const { type } = declaration;
  return type === 'vec2' ? new Vector2() : type === 'vec3' ? new Vector3() : type === 'vec4' ? new Vector4() : 0;
}

function write(held: Held, value: OwnUniformScalar): Held {
  if (typeof value !== 'object') return value;
  (held as Vector4).fromArray(value as number[]);
  return held;
}

/** The uniforms of `declarations` by GLSL name, each holding its declared value. */
export function createOwnUniforms(declarations: readonly UniformDeclaration[]): Record<string, IUniform> {
  const uniforms: Record<string, IUniform> = {};
  for (const declaration of declarations) {
    const value =
      declaration.count === undefined
        ? made(declaration)
        : Array.from({ length: declaration.count }, () => made(declaration));
    uniforms[declaration.name] = { value };
  }
  writeOwnUniforms(uniforms, declarations);
  return uniforms;
}

/** Writes each uniform's value: the one given in `values`, else its declared one. */
export function writeOwnUniforms(
  uniforms: Record<string, IUniform>,
  declarations: readonly UniformDeclaration[],
  values: Readonly<Record<string, OwnUniformValue>> = {},
): void {
  for (const declaration of declarations) {
    const uniform = uniforms[declaration.name];
    if (!uniform) continue;
    const value = values[declaration.name] ?? declaration.value;
    if (declaration.count === undefined) uniform.value = write(uniform.value as Held, value as OwnUniformScalar);
    else {
      const held = uniform.value as Held[];
      (value as readonly OwnUniformScalar[]).forEach((item, i) => (held[i] = write(held[i] as Held, item)));
    }
  }
}
