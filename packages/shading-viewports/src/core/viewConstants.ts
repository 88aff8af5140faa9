/** The perspective camera every viewport uses: on +Z looking at the origin, up +Y. */
export const CAMERA = { fov: 45, distance: 3, near: 0.1, far: 100 } as const;

/** Radians of rotation for a drag across a whole viewport's width. */
export const DRAG_RADIANS_PER_WIDTH = Math.PI;

/** Radians of rotation for one arrow-key press. */
export const KEY_ROTATION_RADIANS = Math.PI / 18;

/** The colours of every error box the package draws (the component's alert, a shader's failure, the element's attributes, the PNG export). */
export const ERROR_COLORS = {
  background: '#5c1a1a',
  shaderBackground: 'rgba(60, 12, 12, 0.94)',
  text: '#ffe9e9',
  border: '#e06666',
} as const;
