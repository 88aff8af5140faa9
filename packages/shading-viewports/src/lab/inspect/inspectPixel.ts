import type { Vec3 } from '../../core/lightingEquation';
import { LIGHTING_EQUATIONS, type LightingTerms } from '../../core/lightingTerms';
import type { LightingInputs } from '../../models/ReferenceShader';
import { clipTriangle, type ClipVertex } from '../../reference/clipTriangle';
import { faceNormalEye } from '../../reference/faceNormalEye';
import { rasterizeTriangle, toWindow } from '../../reference/rasterizeTriangle';
import { referenceScene, vertexStage, type ReferenceScene, type ShadedVertex } from '../../reference/referenceScene';
import type { InterpolationMode, ReferenceFrame, ReferenceOptions } from '../../reference/referenceTypes';
import { blendCorners } from './blendCorners';
import type { CornerWeights, InspectedVertex, PixelInspection } from './PixelInspection';

// The scene of each frame inspected, prepared once (the mesh read, the matrices made): the inspector runs on every
// pointer move, the preparation costs as much as a few thousand inspections.
const scenes = new WeakMap<ReferenceFrame, { options: ReferenceOptions; scene: ReferenceScene }>();

function sceneOf(options: ReferenceOptions, frame: ReferenceFrame): ReferenceScene {
  const cached = scenes.get(frame);
  if (cached && cached.options === options) return cached.scene;
  const scene = referenceScene(options);
  if (scene.width !== frame.width || scene.height !== frame.height) {
    throw new RangeError(
      `inspectPixel: the frame is ${frame.width} x ${frame.height} but the options draw ${scene.width} x ${scene.height}`,
    );
  }
  scenes.set(frame, { options, scene });
  return scene;
}

/** A varying that is 1 at one corner and 0 at the other two: interpolated, it is that corner's weight. */
const CORNER_MARKS = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
] as const;

/**
 * The fragment the rasteriser makes at pixel (x, y) from the clipped polygon (a fan of triangles, as the reference
 * draws it), in one interpolation mode: its depth and varyings, or null when the polygon does not cover the pixel.
 */
function fragmentAt(
  polygon: readonly ClipVertex[],
  scene: ReferenceScene,
  x: number,
  y: number,
  interpolation: InterpolationMode,
) {
  let fragment: { depth: number; varyings: Float64Array } | null = null;
  for (let k = 1; k + 1 < polygon.length; k++) {
    rasterizeTriangle(
      polygon[0]!,
      polygon[k]!,
      polygon[k + 1]!,
      scene.width,
      scene.height,
      interpolation,
      (_x, _y, depth, varyings) => {
        fragment = { depth, varyings: varyings.slice() };
      },
      scene.subpixelBits,
      { x, y, width: 1, height: 1 },
    );
  }
  return fragment as { depth: number; varyings: Float64Array } | null;
}

/** Three of a thing, one per corner. */
function perCorner<T>(make: (k: 0 | 1 | 2) => T): [T, T, T] {
  return [make(0), make(1), make(2)];
}

const vec3 = (v: readonly number[]): Vec3 => [v[0]!, v[1]!, v[2]!];

type WindowPoint = { x: number; y: number };

/** Twice the signed area of the window-space triangle (p, q, r). */
function area2(p: WindowPoint, q: WindowPoint, r: WindowPoint): number {
  return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
}

/** α, β, γ as ratios of areas: the sub-triangle opposite each corner over the whole, P the pixel centre. */
function areaRatios(corners: readonly [WindowPoint, WindowPoint, WindowPoint], px: number, py: number): CornerWeights {
  const [a, b, c] = corners;
  const p = { x: px, y: py };
  const whole = area2(a, b, c);
  return [area2(p, b, c) / whole, area2(a, p, c) / whole, area2(a, b, p) / whole];
}

function lightingWith(
  scene: ReferenceScene,
  inputs: LightingInputs,
  equation: keyof typeof LIGHTING_EQUATIONS,
): LightingTerms {
  const { uniforms } = scene;
  return LIGHTING_EQUATIONS[equation](
    inputs.normal,
    inputs.positionEye,
    uniforms.lightEye,
    uniforms.material,
    uniforms.lightColor,
  );
}

function inspectVertex(scene: ReferenceScene, index: number, shaded: ShadedVertex): InspectedVertex {
  const { mesh, shader } = scene;
  const [, , z, w] = shaded.vertex.position;
  const site = scene.colors ? undefined : shader.lighting;
  const window = z >= -w ? toWindow(shaded.vertex, scene.width, scene.height, scene.subpixelBits) : null;
  return {
    index,
    position: [
      mesh.positions[3 * index] as number,
      mesh.positions[3 * index + 1] as number,
      mesh.positions[3 * index + 2] as number,
    ],
    positionEye: shaded.positionEye,
    normalEye: mesh.normals ? shaded.normalEye : null,
    clip: shaded.vertex.position,
    window: window && { x: window.x, y: window.y, depth: window.depth },
    varyings: shaded.vertex.varyings,
    lighting:
      site?.stage === 'vertex'
        ? lightingWith(scene, site.inputs(shaded.positionEye, shaded.normalEye), site.equation)
        : null,
  };
}

/**
 * What the reference renderer computed at pixel (x, y) of `frame` (row 0 at the top), which must be
 * `renderReferenceFrame(options)`'s output: null over the background (or outside the frame), else the triangle, its
 * corners after the vertex stage, the barycentric weights of the pixel centre (the slides' area ratios and the
 * perspective-correct ones the rasteriser used), the varyings, and the lighting's vectors and terms, per pixel
 * (flat, Phong, Blinn-Phong) or per corner (Gouraud, with the corners' colours blended as the picture blends them).
 * Every value is the reference's own: its scene, vertex stage, clipping, rasteriser and lighting functions run again
 * for this one triangle and pixel. The frame's scene is prepared on the first call and kept while the frame lives;
 * a call then takes some tens of microseconds (measured on the teapot: 30–60 µs).
 */
export function inspectPixel(
  options: ReferenceOptions,
  frame: ReferenceFrame,
  x: number,
  y: number,
): PixelInspection | null {
  if (!Number.isInteger(x) || !Number.isInteger(y))
    throw new TypeError(`inspectPixel: x and y must be whole pixel numbers, got ${x}, ${y}`);
  if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) return null;
  const pixel = y * frame.width + x;
  const triangle = frame.triangle[pixel] as number;
  if (triangle < 0) return null;
  const scene = sceneOf(options, frame);
  const { mesh, shader, uniforms } = scene;
  const indices = perCorner((k) => mesh.indices[3 * triangle + k]!);
  const shaded = perCorner((k) => vertexStage(scene, indices[k]));

  const eyePositions = new Float64Array(9);
  shaded.forEach((corner, k) => eyePositions.set(corner.positionEye, 3 * k));
  const faceNormal = faceNormalEye(eyePositions, 0, 1, 2);

  // The corners with one more varying each, their mark: clipping and interpolation treat it like every other
  // varying, so the fragment's marks are the weights the rasteriser used for this pixel, clipping included.
  const count = shaded[0].vertex.varyings.length;
  const marked = perCorner((k) => ({
    position: shaded[k].vertex.position,
    varyings: [...shaded[k].vertex.varyings, ...CORNER_MARKS[k]],
  }));
  const polygon = clipTriangle(...marked);
  const clipped = polygon.length !== 3 || polygon.some((corner, k) => corner !== marked[k]);
  const drawn = fragmentAt(polygon, scene, x, y, scene.interpolation);
  const other = fragmentAt(polygon, scene, x, y, scene.interpolation === 'perspective' ? 'affine' : 'perspective');
  if (!drawn || !other || drawn.depth !== frame.depth[pixel]) {
    throw new Error(
      `inspectPixel: triangle ${triangle} does not give pixel (${x}, ${y}) its depth: the frame was not drawn from these options`,
    );
  }
  const marksOf = (fragment: { varyings: Float64Array }): CornerWeights => [
    fragment.varyings[count]!,
    fragment.varyings[count + 1]!,
    fragment.varyings[count + 2]!,
  ];
  const [perspective, affine] =
    scene.interpolation === 'perspective' ? [marksOf(drawn), marksOf(other)] : [marksOf(other), marksOf(drawn)];
  const usedWeights = scene.interpolation === 'perspective' ? perspective : affine;

  const vertices = perCorner((k) => inspectVertex(scene, indices[k], shaded[k]));
  const [wa, wb, wc] = vertices.map((v) => v.window);
  const varyings = drawn.varyings.subarray(0, count);
  const site = scene.colors ? undefined : shader.lighting;
  const lightingInputs = site?.stage === 'fragment' ? site.inputs(varyings, faceNormal) : null;
  const [ca, cb, cc] = vertices.map((v) => v.lighting?.color);
  return {
    x,
    y,
    model: scene.model,
    triangle,
    vertexIndices: indices,
    rgb: [frame.pixels[4 * pixel]!, frame.pixels[4 * pixel + 1]!, frame.pixels[4 * pixel + 2]!],
    depth: drawn.depth,
    clipped,
    vertices,
    weights: {
      areaRatios: !clipped && wa && wb && wc ? areaRatios([wa, wb, wc], x + 0.5, y + 0.5) : null,
      perspective,
      affine,
      used: scene.interpolation,
      usedWeights,
    },
    varyings: [...varyings],
    pointEye: vec3(blendCorners(usedWeights, [shaded[0].positionEye, shaded[1].positionEye, shaded[2].positionEye])),
    faceNormal,
    lightingInputs,
    lighting: lightingInputs && site ? lightingWith(scene, lightingInputs, site.equation) : null,
    blendedVertexColor: ca && cb && cc ? vec3(blendCorners(usedWeights, [ca, cb, cc])) : null,
    color: shader.fragment(varyings, faceNormal, uniforms),
    lightEye: uniforms.lightEye,
  };
}
