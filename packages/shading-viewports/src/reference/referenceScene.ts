import { Vector3, Vector4 } from 'three';
import type { Vec3 } from '../core/lightingEquation';
import type { Rgb } from '../core/materialPresets';
import { customModel, isShadingModel, type ShadingModel } from '../models/shadingModels';
import { customReferenceShader } from '../models/customReference';
import { noReferenceSentence } from '../models/ModelDefinition';
import { fromBufferGeometry } from '../mesh/build/fromBufferGeometry';
import { MODEL_LIST, describe } from '../props/describe';
import type { ClipVertex } from './clipTriangle';
import { readMesh, type ReferenceMesh } from './readMesh';
import { referenceMatrices, type ReferenceMatrices } from './referenceMatrices';
import { referenceInputs } from './referenceInputs';
import { REFERENCE_SHADERS, type ReferenceShader, type ReferenceUniforms } from './referenceShaders';
import type { InterpolationMode, ReferenceOptions } from './referenceTypes';

/**
 * The fixed-point precision of the window positions the GPU rasterises, in bits below the pixel: SwiftShader, the
 * CPU rasteriser behind the package's suite and its grading CLI, rounds corners to 1/16 pixel (measured: 4 bits gave
 * the smallest difference over the seeded random scenes of tests/visual/referenceRandom.spec.ts, against 3, 5 and 8).
 */
export const DEFAULT_SUBPIXEL_BITS = 4;

/** Everything a reference picture is drawn from, each value checked: what comes before the vertex stage. */
export interface ReferenceScene {
  width: number;
  height: number;
  model: ShadingModel;
  shader: ReferenceShader;
  /** The mesh as the component draws it (degenerate triangles dropped, normals computed where it has none). */
  mesh: ReferenceMesh;
  matrices: ReferenceMatrices;
  uniforms: ReferenceUniforms;
  interpolation: InterpolationMode;
  subpixelBits: number;
  background: Rgb;
  /** `mode: 'colors'`: the vertex colours interpolated, unlit (colors.vert.glsl / colors.frag.glsl), instead of the model's shader. */
  colors: boolean;
}

/**
 * Reads and checks the options of a reference picture, prepares its mesh and computes the draw's matrices and the
 * shaders' uniforms: the part of `renderReferenceFrame` that is the same for every vertex and pixel.
 */
export function referenceScene(options: ReferenceOptions): ReferenceScene {
  const { width, height, model } = options;
  if (!Number.isInteger(width) || !Number.isInteger(height) || width <= 0 || height <= 0) {
    throw new TypeError(
      `renderReference: width and height must be positive whole numbers (the canvas's pixels), got ${describe(width)} x ${describe(height)}`,
    );
  }
  if (!isShadingModel(model))
    throw new TypeError(`renderReference: model must be one of ${MODEL_LIST}, got ${describe(model)}`);
  const mode = options.mode ?? 'triangles';
  if (mode !== 'triangles' && mode !== 'colors')
    throw new TypeError(`renderReference: mode must be 'triangles' or 'colors', got ${describe(mode)}`);
  const colors = mode === 'colors';
  const scene = referenceInputs(model, options);
  const custom = customModel(model);
  const shader =
    options.shader ?? REFERENCE_SHADERS[model] ?? (custom && customReferenceShader(custom, scene.modelUniforms[model]));
  if (!shader) throw new TypeError(`renderReference: ${noReferenceSentence(custom?.label ?? model)}`);

  // The geometry the component would draw: the same loader step, so a mesh without normals gets the very normals the
  // component computes (welded, creased at creaseAngle), and degenerate triangles are dropped as there.
  const build: { creaseAngle?: number; recomputeNormals?: boolean } = {};
  if (options.creaseAngle !== undefined) build.creaseAngle = options.creaseAngle;
  if (options.recomputeNormals) build.recomputeNormals = true;
  const prepared = fromBufferGeometry(options.geometry, build);
  const mesh = readMesh(prepared);
  if (!colors && shader.usesNormals && !mesh.normals)
    throw new TypeError(`renderReference: ${model} shading needs a "normal" attribute`);
  if (colors && !mesh.colors)
    throw new TypeError('renderReference: mode "colors" needs a "color" attribute (the vertex colours)');
  const matrices = referenceMatrices({
    center: mesh.center,
    radius: mesh.radius,
    scale: scene.scale,
    rotation: scene.rotation,
    zoom: scene.zoom,
    aspect: width / height,
    normalMatrix: scene.normalMatrix,
  });
  const lightEye = new Vector3(...scene.lightWorld);
  if (options.lightTransform !== 'none') lightEye.applyMatrix4(matrices.view);
  // The uniforms the registry's shaders read, then what any other prop of the scene does to them (its table entry).
  const base: ReferenceUniforms = {
    material: scene.material,
    lightColor: scene.lightColor,
    lightEye: [lightEye.x, lightEye.y, lightEye.z],
  };
  const uniforms = scene.effects.reduce((current, effect) => effect(current), base);
  const interpolation = options.interpolation ?? 'perspective';
  const subpixelBits = options.subpixelBits ?? DEFAULT_SUBPIXEL_BITS;
  if (!Number.isInteger(subpixelBits) || subpixelBits < 0 || subpixelBits > 16)
    throw new TypeError(
      `renderReference: subpixelBits must be a whole number from 0 to 16, got ${describe(subpixelBits)}`,
    );
  return {
    width,
    height,
    model,
    shader,
    mesh,
    matrices,
    uniforms,
    interpolation,
    subpixelBits,
    background: scene.background,
    colors,
  };
}

/** One vertex after the vertex stage: its eye-space position and normal, and what it hands to the rasteriser. */
export interface ShadedVertex {
  /** modelViewMatrix * vec4(position, 1.0), its x, y, z. */
  positionEye: Vec3;
  /** normalMatrix * normal, not normalised (as the GLSL gets it); zero for a mesh without normals. */
  normalEye: Vec3;
  /** The clip-space position and the shader's varyings. */
  vertex: ClipVertex;
}

// Scratch vectors of the vertex stage, which runs once per vertex of every picture.
const p = new Vector3();
const n = new Vector3();
const clip = new Vector4();

/** The vertex stage for vertex `i` of the scene's mesh, as the GPU runs it once per vertex. */
export function vertexStage(scene: ReferenceScene, i: number): ShadedVertex {
  const { mesh, matrices, shader, uniforms } = scene;
  p.set(mesh.positions[3 * i] as number, mesh.positions[3 * i + 1] as number, mesh.positions[3 * i + 2] as number);
  p.applyMatrix4(matrices.modelView); // positionEye = modelViewMatrix * vec4(position, 1.0)
  if (mesh.normals) {
    n.set(mesh.normals[3 * i] as number, mesh.normals[3 * i + 1] as number, mesh.normals[3 * i + 2] as number);
    n.applyMatrix3(matrices.normalMatrix); // normalMatrix * normal
  } else {
    n.set(0, 0, 0);
  }
  // gl_Position = projectionMatrix * positionEye; for a perspective camera w = −z_eye, the distance in front.
  clip.set(p.x, p.y, p.z, 1).applyMatrix4(matrices.projection);
  const positionEye: Vec3 = [p.x, p.y, p.z];
  const normalEye: Vec3 = [n.x, n.y, n.z];
  // colors.vert.glsl passes the vertex's colour on as it is; a model's vertex stage computes its varyings.
  const varyings =
    scene.colors && mesh.colors
      ? [mesh.colors[3 * i] as number, mesh.colors[3 * i + 1] as number, mesh.colors[3 * i + 2] as number]
      : shader.vertex(positionEye, normalEye, uniforms);
  return { positionEye, normalEye, vertex: { position: [clip.x, clip.y, clip.z, clip.w], varyings } };
}
