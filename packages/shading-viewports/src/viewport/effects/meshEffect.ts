import type { Object3D } from 'three';
import { RENDER_MODES } from '../../mesh/modes/modeGeometry';
import { hasVertexColors } from '../../mesh/modes/vertexColors';
import { modeGeometry } from '../../store/createShadingStore';
import type { ViewEffect } from './ViewEffect';

/**
 * The `mesh` and `mode` props (and a failed or waiting student program): which drawable shows, with which geometry and
 * material, centred and scaled to the unit sphere. Lines and points share the triangles' vertices; their index (or
 * none) is built once, when first drawn. A student shader that failed shows its message instead of the mesh. Colours
 * mode draws the triangles with the colours program, never a student's, and only a mesh that has colours (the
 * component says so for one without: useModeCheck).
 */
export const meshEffect: ViewEffect = {
  reads: ['mesh', 'mode', 'studentShaders', 'shaderErrors'],
  apply(view, state) {
    const failed = state.shaderErrors[view.model] !== undefined;
    const own = view.student;
    const material = own?.material ?? view.material;
    for (const mode of RENDER_MODES) {
      const drawable = view.drawables[mode];
      const student = own && mode !== 'colors' ? own : null;
      if (student) drawable.onBeforeRender = view.writeBound;
      else delete (drawable as Partial<Pick<Object3D, 'onBeforeRender'>>).onBeforeRender;
      // Lines and points are built for the mode shown only; the others are the mesh's own geometry.
      const geometry =
        state.mesh &&
        ((mode === 'lines' || mode === 'points') && mode !== state.mode
          ? state.mesh[mode]
          : modeGeometry(state.mesh, mode));
      const drawn = mode === 'colors' ? !!geometry && hasVertexColors(geometry) : !!geometry && !failed;
      drawable.visible = mode === state.mode && drawn && !view.waiting;
      drawable.material = mode === 'colors' ? view.colorsMaterial : material;
      if (!geometry || !state.mesh) continue;
      drawable.geometry = student ? student.geometryFor(geometry) : geometry;
      drawable.scale.setScalar(state.mesh.scale);
      drawable.position.copy(state.mesh.center).multiplyScalar(-state.mesh.scale);
    }
  },
};
