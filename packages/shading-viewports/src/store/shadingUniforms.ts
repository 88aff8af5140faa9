import { Vector3, type IUniform } from 'three';
import type { ShadingState } from './createShadingStore';

/** The uniforms of the table in `uniformTable.ts`, as objects shared by the materials of all viewports of one instance. */
export interface ShadingUniforms {
  [name: string]: IUniform;
  uLightPosition: IUniform<Vector3>;
  uLightColor: IUniform<Vector3>;
  uAmbient: IUniform<Vector3>;
  uDiffuse: IUniform<Vector3>;
  uSpecular: IUniform<Vector3>;
  uShininess: IUniform<number>;
  uPointSize: IUniform<number>;
}

/** Creates one instance's uniform objects; every viewport's material holds these very objects. */
export function createShadingUniforms(): ShadingUniforms {
  return {
    uLightPosition: { value: new Vector3() },
    uLightColor: { value: new Vector3() },
    uAmbient: { value: new Vector3() },
    uDiffuse: { value: new Vector3() },
    uSpecular: { value: new Vector3() },
    uShininess: { value: 1 },
    uPointSize: { value: 1 },
  };
}

/** Writes the store's light and material into the uniforms (one write serves all viewports). */
export function writeShadingUniforms(uniforms: ShadingUniforms, state: ShadingState): void {
  uniforms.uLightPosition.value.set(...state.light.position);
  uniforms.uLightColor.value.set(...state.light.color);
  uniforms.uAmbient.value.set(...state.material.ambient);
  uniforms.uDiffuse.value.set(...state.material.diffuse);
  uniforms.uSpecular.value.set(...state.material.specular);
  uniforms.uShininess.value = state.material.shininess;
  uniforms.uPointSize.value = state.pointSize;
}
