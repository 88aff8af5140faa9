import type { Object3D } from 'three';
import { RENDER_MODES } from '../../mesh/modes/modeGeometry';
import { modeGeometry } from '../../store/createShadingStore';
import type { ViewEffect } from './ViewEffect';

/**
 * The `mesh` and `mode` props (and a failed or waiting student program): which drawable shows, with which geometry and
 * material, centred and scaled to the unit sphere. Lines and points share the triangles' vertices; their index (or
 * none) is built once, when first drawn. A student shader that failed shows its message instead of the mesh.
 */
export const meshEffect: ViewEffect = {
  reads: ['mesh', 'mode', 'studentShaders', 'shaderErrors'],
  apply(view, state) {
    const failed = state.shaderErrors[view.model] !== undefined;
    const own = view.student;
    const material = own?.material ?? view.material;
    for (const mode of RENDER_MODES) {
      const drawable = view.drawables[mode];
      if (own) drawable.onBeforeRender = view.writeBound;
      else delete (drawable as Partial<Pick<Object3D, 'onBeforeRender'>>).onBeforeRender;
      const geometry = state.mesh && (mode === 'triangles' ? state.mesh.geometry : mode === state.mode ? modeGeometry(state.mesh, mode) : state.mesh[mode]);
      drawable.visible = mode === state.mode && !!geometry && !failed && !view.waiting;
      drawable.material = material;
      if (!geometry || !state.mesh) continue;
      drawable.geometry = own ? own.geometryFor(geometry) : geometry;
      drawable.scale.setScalar(state.mesh.scale);
      drawable.position.copy(state.mesh.center).multiplyScalar(-state.mesh.scale);
    }
  },
};
