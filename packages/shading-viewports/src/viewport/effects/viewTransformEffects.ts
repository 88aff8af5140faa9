import type { ViewEffect } from './ViewEffect';

/** The `scale` prop: the non-uniform scale of the normalised model (the normal-matrix lesson). */
export const scaleEffect: ViewEffect = {
  reads: ['scale'],
  apply: (view, state) => view.scaleGroup.scale.set(...state.scale),
};

/** The viewport's rotation (the `rotation` prop, drags, keys): the rotation group's quaternion. */
export const rotationEffect: ViewEffect = {
  reads: ['rotations'],
  apply: (view, state) => {
    const rotation = state.rotations[view.slot];
    if (rotation) view.group.quaternion.copy(rotation);
    else view.group.quaternion.identity();
  },
};

/** The `zoom` prop: the camera's zoom, shared by all viewports. */
export const zoomEffect: ViewEffect = {
  reads: ['zoom'],
  apply: (view, state) => {
    if (!view.camera || view.camera.zoom === state.zoom) return;
    view.camera.zoom = state.zoom;
    view.camera.updateProjectionMatrix();
  },
};

/** The `background` prop: the clear colour, taken as written (the canvas is linear, so three converts nothing). */
export const backgroundEffect: ViewEffect = {
  reads: ['background'],
  apply: (view, state) => view.clearColor.setRGB(...state.background),
};
