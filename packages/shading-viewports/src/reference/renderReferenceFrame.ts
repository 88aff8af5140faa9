import { Vector3, Vector4 } from 'three';
import type { Vec3 } from '../core/lightingEquation';
import { isShadingModel } from '../models/shadingModels';
import { fromBufferGeometry } from '../mesh/build/fromBufferGeometry';
import { MODEL_LIST, describe } from '../props/describe';
import { clipTriangle, type ClipVertex } from './clipTriangle';
import { rasterizeTriangle } from './rasterizeTriangle';
import { readMesh } from './readMesh';
import { weldedCorners } from './weldedCorners';
import { referenceMatrices } from './referenceMatrices';
import { referenceInputs } from './referenceInputs';
import { REFERENCE_SHADERS, type ReferenceUniforms } from './referenceShaders';
import type { ReferenceFrame, ReferenceOptions } from './referenceTypes';

/**
 * The fixed-point precision of the window positions the GPU rasterises, in bits below the pixel: SwiftShader, the
 * CPU rasteriser behind the package's suite and its grading CLI, rounds corners to 1/16 pixel (measured: 4 bits gave
 * the smallest difference over the seeded random scenes of tests/visual/referenceRandom.spec.ts, against 3, 5 and 8).
 */
export const DEFAULT_SUBPIXEL_BITS = 4;

/** An 8-bit channel from a colour in [0, 1]: the nearest of the 256 levels, as the GPU writes a UNORM8 target. */
function toByte(c: number): number {
  return Math.round(Math.min(1, Math.max(0, c)) * 255);
}

/**
 * Renders one viewport in software, step by step as the GPU does, and returns the image with its triangle and depth
 * buffers: vertex stage → clipping → perspective divide and viewport → rasterisation → depth test → fragment stage.
 */
export function renderReferenceFrame(options: ReferenceOptions): ReferenceFrame {
  const { width, height, model } = options;
  if (!Number.isInteger(width) || !Number.isInteger(height) || width <= 0 || height <= 0) {
    throw new TypeError(`renderReference: width and height must be positive whole numbers (the canvas's pixels), got ${describe(width)} x ${describe(height)}`);
  }
  if (!isShadingModel(model)) throw new TypeError(`renderReference: model must be one of ${MODEL_LIST}, got ${describe(model)}`);
  const mode = options.mode ?? 'triangles';
  if (mode !== 'triangles' && mode !== 'colors') throw new TypeError(`renderReference: mode must be 'triangles' or 'colors', got ${describe(mode)}`);
  const colors = mode === 'colors';
  const shader = options.shader ?? REFERENCE_SHADERS[model];
  const scene = referenceInputs(model, options);

  // The geometry the component would draw: the same loader step, so a mesh without normals gets the very normals the
  // component computes (welded, creased at creaseAngle), and degenerate triangles are dropped as there.
  const build: { creaseAngle?: number; recomputeNormals?: boolean } = {};
  if (options.creaseAngle !== undefined) build.creaseAngle = options.creaseAngle;
  if (options.recomputeNormals) build.recomputeNormals = true;
  const prepared = fromBufferGeometry(options.geometry, build);
  const mesh = readMesh(prepared);
  if (!colors && shader.usesNormals && !mesh.normals) throw new TypeError(`renderReference: ${model} shading needs a "normal" attribute`);
  if (colors && !mesh.colors) throw new TypeError('renderReference: mode "colors" needs a "color" attribute (the vertex colours)');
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
  const uniforms: ReferenceUniforms = {
    material: scene.material,
    lightColor: scene.lightColor,
    lightEye: [lightEye.x, lightEye.y, lightEye.z],
  };
  const interpolation = options.interpolation ?? 'perspective';
  const subpixelBits = options.subpixelBits ?? DEFAULT_SUBPIXEL_BITS;
  if (!Number.isInteger(subpixelBits) || subpixelBits < 0 || subpixelBits > 16) throw new TypeError(`renderReference: subpixelBits must be a whole number from 0 to 16, got ${describe(subpixelBits)}`);

  // 1. Vertex stage, once per vertex (an indexed mesh shares its vertices between triangles, as on the GPU).
  const vertexCount = mesh.positions.length / 3;
  const eyePositions = new Float64Array(vertexCount * 3);
  const vertices: ClipVertex[] = new Array(vertexCount);
  const p = new Vector3();
  const n = new Vector3();
  const clip = new Vector4();
  for (let i = 0; i < vertexCount; i++) {
    p.set(mesh.positions[3 * i] as number, mesh.positions[3 * i + 1] as number, mesh.positions[3 * i + 2] as number);
    p.applyMatrix4(matrices.modelView); // positionEye = modelViewMatrix * vec4(position, 1.0)
    eyePositions.set([p.x, p.y, p.z], 3 * i);
    if (mesh.normals) {
      n.set(mesh.normals[3 * i] as number, mesh.normals[3 * i + 1] as number, mesh.normals[3 * i + 2] as number);
      n.applyMatrix3(matrices.normalMatrix); // normalMatrix * normal
    }
    // gl_Position = projectionMatrix * positionEye; for a perspective camera w = −z_eye, the distance in front.
    clip.set(p.x, p.y, p.z, 1).applyMatrix4(matrices.projection);
    // colors.vert.glsl passes the vertex's colour on as it is; a model's vertex stage computes its varyings.
    const varyings = colors && mesh.colors ? [mesh.colors[3 * i] as number, mesh.colors[3 * i + 1] as number, mesh.colors[3 * i + 2] as number] : shader.vertex([p.x, p.y, p.z], [n.x, n.y, n.z], uniforms);
    vertices[i] = { position: [clip.x, clip.y, clip.z, clip.w], varyings };
  }

  // The framebuffer: colour cleared to the background, depth to the far plane (1), no triangle anywhere.
  const background = scene.background;
  const pixels = new Uint8ClampedArray(width * height * 4);
  for (let i = 0; i < width * height; i++) pixels.set([toByte(background[0]), toByte(background[1]), toByte(background[2]), 255], 4 * i);
  const depthBuffer = new Float64Array(width * height).fill(1);
  const triangleBuffer = new Int32Array(width * height).fill(-1);

  const triangleCount = mesh.indices.length / 3;
  for (let t = 0; t < triangleCount; t++) {
    const ia = mesh.indices[3 * t] as number;
    const ib = mesh.indices[3 * t + 1] as number;
    const ic = mesh.indices[3 * t + 2] as number;

    // The plane's normal in eye space, for flat shading: cross of two edges, turned to the camera's side. The camera
    // is the eye-space origin, so "towards the viewer" means N · positionEye < 0 for any point of the plane.
    const ea = new Vector3().fromArray(eyePositions, 3 * ia);
    const face = new Vector3().fromArray(eyePositions, 3 * ib).sub(ea).cross(new Vector3().fromArray(eyePositions, 3 * ic).sub(ea)).normalize();
    if (face.dot(ea) > 0) face.negate();
    const faceNormal: Vec3 = [face.x, face.y, face.z];

    // 2. Clipping against the near and far planes; the piece left is convex, drawn as a fan of triangles.
    const polygon = clipTriangle(vertices[ia]!, vertices[ib]!, vertices[ic]!);
    for (let k = 1; k + 1 < polygon.length; k++) {
      // 3. Rasterisation, 4. depth test (nearest wins; a tie goes to the later triangle, as with three's
      // default LessEqualDepth), 5. fragment stage for the pixels that pass.
      rasterizeTriangle(polygon[0]!, polygon[k]!, polygon[k + 1]!, width, height, interpolation, (x, y, depth, varyings) => {
        const i = y * width + x;
        if (depth > depthBuffer[i]!) return;
        depthBuffer[i] = depth;
        triangleBuffer[i] = t;
        // colors.frag.glsl writes the interpolated colour as it is.
        const rgb = colors ? [varyings[0] as number, varyings[1] as number, varyings[2] as number] : shader.fragment(varyings, faceNormal, uniforms);
        pixels[4 * i] = toByte(rgb[0]);
        pixels[4 * i + 1] = toByte(rgb[1]);
        pixels[4 * i + 2] = toByte(rgb[2]);
        pixels[4 * i + 3] = 255;
      }, subpixelBits);
    }
  }
  return { width, height, pixels, triangle: triangleBuffer, depth: depthBuffer, corners: weldedCorners(mesh.positions, mesh.indices) };
}
