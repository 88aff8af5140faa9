import { Vector3, type IUniform } from 'three';
import { UNIFORM_TABLE, type ShadingUniforms } from '../props/uniformTable';
import type { ShadingState } from './createShadingStore';

/** Creates one instance's uniform objects (a `vec3` as a Vector3, a `float` as a number); every material holds these very objects. */
export function createShadingUniforms(): ShadingUniforms {
  return Object.fromEntries(UNIFORM_TABLE.map((row) => [row.name, { value: row.type === 'vec3' ? new Vector3() : 0 }]));
}

/** Writes every uniform from the store prop it belongs to, as its table entry says (one write serves all viewports). */
export function writeShadingUniforms(uniforms: ShadingUniforms, state: ShadingState): void {
  for (const row of UNIFORM_TABLE) {
    const value = row.value(state[row.prop as keyof ShadingState]);
    const uniform = uniforms[row.name] as IUniform<Vector3 | number>;
    if (typeof value === 'number') uniform.value = value;
    else (uniform.value as Vector3).set(value[0], value[1], value[2]);
  }
}
