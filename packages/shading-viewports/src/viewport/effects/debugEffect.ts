import type { BufferAttribute } from 'three';
import { NO_DEBUG_VIEWS } from '../../props/debugViews';
import { modeGeometry } from '../../store/createShadingStore';
import type { ViewEffect } from './ViewEffect';

/**
 * The `debug` prop's wireframe and light views (and the `light` prop, which the marker follows): the edges over the
 * mesh, drawn with the lines' index, and the light as a marker with a line to the model's centre. The normals view is a
 * define (definesEffect).
 */
export const debugEffect: ViewEffect = {
  reads: ['debug', 'mesh', 'light', 'shaderErrors', 'studentShaders'],
  apply(view, state) {
    const debug = state.debug[view.model] ?? NO_DEBUG_VIEWS;
    const failed = state.shaderErrors[view.model] !== undefined;
    const edges = state.mesh && debug.wireframe ? modeGeometry(state.mesh, 'lines') : state.mesh?.lines;
    view.wireframe.visible = debug.wireframe && !!edges && !failed;
    if (edges && state.mesh) {
      view.wireframe.geometry = edges;
      view.wireframe.scale.setScalar(state.mesh.scale);
      view.wireframe.position.copy(state.mesh.center).multiplyScalar(-state.mesh.scale);
    }
    (view.student?.material ?? view.material).polygonOffset = debug.wireframe;
    view.colorsMaterial.polygonOffset = debug.wireframe;

    view.light.visible = debug.light && !failed;
    view.marker.position.set(...state.light.position);
    const line = view.lightLine.geometry.getAttribute('position') as BufferAttribute;
    line.setXYZ(1, ...state.light.position);
    line.needsUpdate = true;
  },
};
