// The props the instance's store holds, a group of the prop table (propTable.ts): the canvases draw them, and the
// panel writes them. An entry marked with scenePart changes the picture: it is part of a scene (props/sceneProps.ts).
import { RENDER_MODES, type RenderMode } from '../mesh/modes/modeGeometry';
import type { DebugInput, DebugState } from './debugViews';
import type { Rgb } from '../core/materialPresets';
import { debugProp } from './debugProp';
import { lightProp } from './lightProp';
import { materialProp } from './materialProp';
import { colorProp, enumProp, flagProp, numberProp, tripleProp } from './propKinds';
import { scenePart, type PropSpec } from './PropSpec';
import { modelsProp, rotationProp } from './viewportProps';
import { modelUniformsProp } from './modelUniformsProp';

/** Which matrix takes normals to eye space: the right one, or the model-view matrix itself (the classic mistake). */
export type NormalMatrixMode = 'inverse-transpose' | 'model-view';

/** The normal-matrix choices. */
export const NORMAL_MATRIX_MODES: readonly NormalMatrixMode[] = ['inverse-transpose', 'model-view'];

/** Props the instance's store holds: the canvases draw them, and the panel writes them. */
export const STORE_PROPS = {
  /** One viewport per entry, left to right, default: `['flat', 'gouraud', 'phong']`. */
  models: modelsProp,
  /** Point light in world space, default: `{ position: [3, 4, 5], color: '#ffffff' }`. */
  light: scenePart(lightProp),
  /** Camera zoom shared by all viewports (2 = twice as large), default: 1. */
  zoom: scenePart(
    numberProp({
      default: 1,
      attribute: 'zoom',
      propName: 'zoom',
      valid: (zoom) => zoom > 0,
      must: 'a positive number (1 = default, 2 = twice as large)',
      panel: { key: 'zoom', label: 'zoom', settings: { min: 0.25, max: 4, step: 0.01 } },
    }),
  ),
  /** A preset name or `{ ambient, diffuse, specular, shininess }`, default: `'gold'`. */
  material: scenePart(materialProp),
  /** When true a drag in one viewport rotates all of them; when false only its own, default: false. */
  linked: flagProp({ default: false, attribute: 'linked', propName: 'linked', panelLabel: 'linked' }),
  /** How the mesh is drawn: `'triangles'`, `'lines'` (each edge once), `'points'` (each vertex once) or `'colors'` (the vertex colours blended, unlit), default: `'triangles'`. */
  mode: enumProp<RenderMode>({
    values: RENDER_MODES,
    default: 'triangles',
    attribute: 'mode',
    propName: 'mode',
    panelLabel: 'draw as',
  }),
  /** Size of a point in `'points'` mode, in CSS pixels, default: 4. */
  pointSize: numberProp({
    default: 4,
    attribute: 'point-size',
    propName: 'pointSize',
    valid: (size) => size > 0,
    must: 'a positive number of pixels',
    panel: { key: 'pointSize', label: 'point size', settings: { min: 1, max: 16, step: 0.5 } },
    uniform: { name: 'uPointSize', type: 'float', meaning: 'vertex size in pixels, points mode', inPixels: true },
  }),
  /** Non-uniform scale `[sx, sy, sz]` of the normalised model (for the normal-matrix lesson), default: `[1, 1, 1]`. */
  scale: scenePart(
    tripleProp({
      default: [1, 1, 1],
      attribute: 'scale',
      example: '1.5,0.5,1',
      propName: 'scale',
      valid: (scale) => scale.every((s) => s > 0),
      must: 'three positive numbers [sx, sy, sz]',
      panel: { key: 'scale', label: 'scale', min: 0.1, max: 3, step: 0.05 },
    }),
  ),
  /** Matrix for normals: `'inverse-transpose'` (right) or `'model-view'` (the classic mistake), default: `'inverse-transpose'`. */
  normalMatrix: scenePart(
    enumProp<NormalMatrixMode>({
      values: NORMAL_MATRIX_MODES,
      default: 'inverse-transpose',
      attribute: 'normal-matrix',
      propName: 'normalMatrix',
      panelLabel: 'normals by',
    }),
  ),
  /**
   * Debug views per model, e.g. `{ phong: { normals: true, wireframe: true, light: true } }`: the eye-space normal as
   * colour instead of the lighting, the edges over the mesh, the light as a marker; default: all off.
   */
  debug: debugProp as PropSpec<DebugInput, DebugState>,
  /**
   * Each viewport's starting rotation, a unit quaternion `[x, y, z, w]` for all of them or `{ flat?, gouraud?, phong? }`
   * one per model; a drag turns the model from there, and a double-click goes back to it; default: none (`[0, 0, 0, 1]`).
   */
  rotation: scenePart(rotationProp),
  /** Clear colour of the canvases, any CSS colour, default: `'#262626'` (a dark grey). */
  background: scenePart(
    colorProp({ default: '#262626', attribute: 'background', propName: 'background' }) as PropSpec<string, Rgb>,
  ),
  /**
   * Values of the own uniforms of models made by `defineShadingModel`, by model and GLSL name
   * (`{ toon: { uBands: 3 } }`; attribute `uniforms="toon.uBands=3"`), default: their declared values.
   */
  uniforms: scenePart(modelUniformsProp),
};
