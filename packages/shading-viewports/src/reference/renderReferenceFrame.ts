import { Vector3, Vector4 } from 'three';
import type { Vec3 } from '../core/lightingEquation';
import { MATERIAL_PRESETS, isMaterialPresetName, type PhongMaterial, type Rgb } from '../core/materialPresets';
import { parseColor, type ColorInput } from '../core/parseColor';
import { DEFAULT_BACKGROUND, DEFAULT_LIGHT } from '../core/viewConstants';
import { clipTriangle, type ClipVertex } from './clipTriangle';
import { rasterizeTriangle } from './rasterizeTriangle';
import { readMesh } from './readMesh';
import { referenceMatrices } from './referenceMatrices';
import { REFERENCE_SHADERS, type ReferenceUniforms } from './referenceShaders';
import type { ReferenceFrame, ReferenceOptions } from './referenceTypes';

function colour(input: ColorInput | undefined, fallback: ColorInput, what: string): Rgb {
  const rgb = parseColor(input ?? fallback);
  if (!rgb) throw new Error(`renderReference: ${what} must be an [r, g, b] triple in [0, 1] or a CSS colour`);
  return rgb;
}

function resolveMaterial(material: ReferenceOptions['material']): PhongMaterial {
  if (material === undefined) return MATERIAL_PRESETS.gold;
  if (typeof material !== 'string') return material;
  if (!isMaterialPresetName(material)) throw new Error(`renderReference: no material preset "${String(material)}"`);
  return MATERIAL_PRESETS[material];
}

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
    throw new Error(`renderReference: width and height must be positive whole numbers, got ${width} x ${height}`);
  }
  const shader = REFERENCE_SHADERS[model];
  if (!shader) throw new Error(`renderReference: unknown shading model "${String(model)}"`);

  const mesh = readMesh(options.geometry);
  if (shader.usesNormals && !mesh.normals) throw new Error(`renderReference: ${model} shading needs a "normal" attribute`);
  const matrices = referenceMatrices({
    center: mesh.center,
    radius: mesh.radius,
    scale: options.scale ?? [1, 1, 1],
    rotation: options.rotation ?? [0, 0, 0, 1],
    zoom: options.zoom ?? 1,
    aspect: width / height,
    normalMatrix: options.normalMatrix ?? 'inverse-transpose',
  });
  const lightPosition = options.light?.position ?? DEFAULT_LIGHT.position;
  const lightEye = new Vector3(...lightPosition).applyMatrix4(matrices.view);
  const uniforms: ReferenceUniforms = {
    material: resolveMaterial(options.material),
    lightColor: colour(options.light?.color, DEFAULT_LIGHT.color, 'light.color'),
    lightEye: [lightEye.x, lightEye.y, lightEye.z],
  };
  const interpolation = options.interpolation ?? 'perspective';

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
    vertices[i] = { position: [clip.x, clip.y, clip.z, clip.w], varyings: shader.vertex([p.x, p.y, p.z], [n.x, n.y, n.z], uniforms) };
  }

  // The framebuffer: colour cleared to the background, depth to the far plane (1), no triangle anywhere.
  const background = colour(options.background, DEFAULT_BACKGROUND, 'background');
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
        const rgb = shader.fragment(varyings, faceNormal, uniforms);
        pixels[4 * i] = toByte(rgb[0]);
        pixels[4 * i + 1] = toByte(rgb[1]);
        pixels[4 * i + 2] = toByte(rgb[2]);
        pixels[4 * i + 3] = 255;
      });
    }
  }
  return { width, height, pixels, triangle: triangleBuffer, depth: depthBuffer };
}
