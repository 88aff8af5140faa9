import type { BufferGeometry } from 'three';
import type { MaterialPresetName, PhongMaterial } from '../core/materialPresets';
import type { ColorInput } from '../core/parseColor';
import type { MaterialInput, NormalMatrixMode } from '../props/resolveProps';
import type { SceneInputs } from '../props/sceneProps';
import type { RotationInput } from '../props/viewportProps';
import type { ShadingModel } from '../models/shadingModels';
import type { ReferenceShader } from '../models/ReferenceShader';
import type { OwnUniformValue } from '../models/ModelDefinition';

export type { NormalMatrixMode };

/** How the rasteriser blends vertex values across a triangle: perspective-correct (the GPU) or affine (the classic bug). */
export type InterpolationMode = 'perspective' | 'affine';

/** What the reference draws: the shaded triangles (the component's modes `'triangles'`), or the vertex colours (`'colors'`). */
export type ReferenceMode = 'triangles' | 'colors';

/**
 * What `renderReference` draws: the same inputs as one viewport of `<ShadingViewports>`, with every prop that changes
 * the picture (props/sceneProps.ts; those the renderer reads by name are typed here).
 */
export interface ReferenceOptions extends SceneInputs {
  /**
   * The mesh (position, and normal when it has them; indexed or not), prepared exactly as the component prepares a
   * geometry it is given: degenerate triangles dropped, and normals computed (welded, creased) when it has none.
   * Required.
   */
  geometry: BufferGeometry;
  /** The shading model. Required (in `'colors'` mode it picks only the model's rotation of `rotation`). */
  model: ShadingModel;
  /**
   * As the component's `mode` prop, of the modes drawn as triangles: `'triangles'`, shaded by `model`, or `'colors'`,
   * the geometry's `color` attribute blended across each triangle (perspective-correct, as the GPU), unlit; default:
   * `'triangles'`.
   */
  mode?: ReferenceMode;
  /** Point light in world space, as the component's `light` prop; `color` a CSS colour or an RGB triple in [0, 1], default: `{ position: [3, 4, 5], color: '#ffffff' }`. */
  light?: { position?: readonly [number, number, number]; color?: ColorInput };
  /** A preset name, or `{ ambient, diffuse, specular, shininess }` with CSS colours or RGB triples, as the component's `material` prop, default: `'gold'`. */
  material?: PhongMaterial | MaterialInput | MaterialPresetName;
  /** As the component's `creaseAngle` prop: for a mesh without normals, faces meeting at more degrees keep a hard edge, default: 60. */
  creaseAngle?: number;
  /** As the component's `recomputeNormals` prop: compute normals even when the mesh has them, default: false. */
  recomputeNormals?: boolean;
  /** Camera zoom as in `THREE.PerspectiveCamera.zoom` (2 = twice as large), default: 1. */
  zoom?: number;
  /** The viewport's rotation as the component's `rotation` prop: a quaternion `[x, y, z, w]`, or `{ flat?, gouraud?, phong? }` of them, default: `[0, 0, 0, 1]` (none). */
  rotation?: RotationInput;
  /** Non-uniform scale applied after normalisation and before the rotation, default: `[1, 1, 1]`. */
  scale?: readonly [number, number, number];
  /** The matrix that brings normals into eye space, default: `'inverse-transpose'`. */
  normalMatrix?: NormalMatrixMode;
  /** Perspective-correct or affine interpolation of vertex values, default: `'perspective'` (what a GPU does). */
  interpolation?: InterpolationMode;
  /**
   * Window positions are rounded to 1 / 2^subpixelBits of a pixel before rasterising, as a GPU holds them in fixed
   * point; default: 4 (SwiftShader's, the browser of the package's suite and grading CLI; most GPUs use 8), 0: exact.
   */
  subpixelBits?: number;
  /** Draws with this shader in place of the model's own (a variant, e.g. a catalogued mistake of the grading diagnosis), default: the registry entry's. */
  shader?: ReferenceShader;
  /** The own uniforms of models made by `defineShadingModel`, by model and GLSL name (`{ toon: { uBands: 3 } }`), default: their declared values. */
  uniforms?: Readonly<Record<string, Readonly<Record<string, OwnUniformValue>>>>;
  /** `'view'`: `light.position`, in world space, is brought to eye space by the view matrix; `'none'`: it is used as eye-space coordinates as it is (the mistake of a program that lights with the world-space position), default: `'view'`. */
  lightTransform?: 'view' | 'none';
  /** Image width in pixels. Required. */
  width: number;
  /** Image height in pixels. Required. */
  height: number;
  /** Colour where no triangle is drawn, an RGB triple in [0, 1] or a CSS colour, default: `'#262626'`. */
  background?: ColorInput;
}

/** A rendered image together with the buffers behind it, row 0 at the top. */
export interface ReferenceFrame {
  width: number;
  height: number;
  /** RGBA, 8 bits per channel, `width * height * 4` bytes. */
  pixels: Uint8ClampedArray;
  /** The triangle (its number in the geometry's triangle list) that won each pixel, or -1 where the background shows. */
  triangle: Int32Array;
  /** Window depth of each pixel in [0, 1] (0 = near plane), 1 where the background shows. */
  depth: Float64Array;
  /**
   * Three numbers per triangle (in the order of `triangle`'s numbers), one per corner, equal exactly when corners are
   * at the same position: two triangles that share one touch, two that share none only overlap on the screen.
   */
  corners: Uint32Array;
}
