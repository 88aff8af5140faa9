import { clipTriangle, type ClipVertex } from './clipTriangle';
import { faceNormalEye } from './faceNormalEye';
import { rasterizeTriangle } from './rasterizeTriangle';
import { referenceScene, vertexStage } from './referenceScene';
import { weldedCorners } from './weldedCorners';
import type { ReferenceFrame, ReferenceOptions } from './referenceTypes';

export { DEFAULT_SUBPIXEL_BITS } from './referenceScene';

/** An 8-bit channel from a colour in [0, 1]: the nearest of the 256 levels, as the GPU writes a UNORM8 target. */
function toByte(c: number): number {
  return Math.round(Math.min(1, Math.max(0, c)) * 255);
}

/**
 * Renders one viewport in software, step by step as the GPU does, and returns the image with its triangle and depth
 * buffers: vertex stage → clipping → perspective divide and viewport → rasterisation → depth test → fragment stage.
 */
export function renderReferenceFrame(options: ReferenceOptions): ReferenceFrame {
  const scene = referenceScene(options);
  const { width, height, mesh, shader, uniforms, interpolation, subpixelBits } = scene;

  // 1. Vertex stage, once per vertex (an indexed mesh shares its vertices between triangles, as on the GPU).
  const vertexCount = mesh.positions.length / 3;
  const eyePositions = new Float64Array(vertexCount * 3);
  const vertices: ClipVertex[] = new Array(vertexCount);
  for (let i = 0; i < vertexCount; i++) {
    const shaded = vertexStage(scene, i);
    eyePositions.set(shaded.positionEye, 3 * i);
    vertices[i] = shaded.vertex;
  }

  // The framebuffer: colour cleared to the background, depth to the far plane (1), no triangle anywhere.
  const background = scene.background;
  const pixels = new Uint8ClampedArray(width * height * 4);
  for (let i = 0; i < width * height; i++)
    pixels.set([toByte(background[0]), toByte(background[1]), toByte(background[2]), 255], 4 * i);
  const depthBuffer = new Float64Array(width * height).fill(1);
  const triangleBuffer = new Int32Array(width * height).fill(-1);

  const triangleCount = mesh.indices.length / 3;
  for (let t = 0; t < triangleCount; t++) {
    const ia = mesh.indices[3 * t] as number;
    const ib = mesh.indices[3 * t + 1] as number;
    const ic = mesh.indices[3 * t + 2] as number;
    // The plane's normal in eye space, for flat shading.
    const faceNormal = faceNormalEye(eyePositions, ia, ib, ic);

    // 2. Clipping against the near and far planes; the piece left is convex, drawn as a fan of triangles.
    const polygon = clipTriangle(vertices[ia]!, vertices[ib]!, vertices[ic]!);
    for (let k = 1; k + 1 < polygon.length; k++) {
      // 3. Rasterisation, 4. depth test (nearest wins; a tie goes to the later triangle, as with three's
      // default LessEqualDepth), 5. fragment stage for the pixels that pass.
      rasterizeTriangle(
        polygon[0]!,
        polygon[k]!,
        polygon[k + 1]!,
        width,
        height,
        interpolation,
        (x, y, depth, varyings) => {
          const i = y * width + x;
          if (depth > depthBuffer[i]!) return;
          depthBuffer[i] = depth;
          triangleBuffer[i] = t;
          // colors.frag.glsl writes the interpolated colour as it is.
          const rgb = scene.colors
            ? [varyings[0] as number, varyings[1] as number, varyings[2] as number]
            : shader.fragment(varyings, faceNormal, uniforms);
          pixels[4 * i] = toByte(rgb[0]);
          pixels[4 * i + 1] = toByte(rgb[1]);
          pixels[4 * i + 2] = toByte(rgb[2]);
          pixels[4 * i + 3] = 255;
        },
        subpixelBits,
      );
    }
  }
  return {
    width,
    height,
    pixels,
    triangle: triangleBuffer,
    depth: depthBuffer,
    corners: weldedCorners(mesh.positions, mesh.indices),
  };
}
