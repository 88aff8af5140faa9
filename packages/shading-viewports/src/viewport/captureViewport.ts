import {
  PerspectiveCamera,
  WebGLRenderTarget,
  type Camera,
  type IUniform,
  type Scene,
  type WebGLRenderer,
} from 'three';
import { UNIFORM_TABLE } from '../props/uniformTable';
import type { CapturedImage } from '../store/createShadingStore';
import type { ShadingUniforms } from '../props/uniformTable';
import type { ViewTarget } from './ViewTarget';

/**
 * Gives the camera the aspect of the picture's pixels, so the picture is the one the reference renderer draws at
 * the canvas's resolution (the canvas's pixels are floor(CSS size × pixel ratio), whose aspect can differ from the
 * CSS box's by a fraction of a pixel).
 */
export function fitCamera(camera: Camera, width: number, height: number): void {
  if (camera instanceof PerspectiveCamera && camera.aspect !== width / height) {
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
  }
}

/**
 * Draws the viewport again into a render target of `scale` × its canvas resolution and reads it back at once, with
 * the antialiasing of the renderer's context.
 */
export function captureViewport(
  gl: WebGLRenderer,
  scene: Scene,
  camera: Camera,
  uniforms: ShadingUniforms,
  view: ViewTarget,
  scale: number,
): CapturedImage {
  if (view.width <= 0 || view.height <= 0) throw new RangeError('The viewport has no size yet: it is not laid out');
  const width = Math.max(1, Math.round(view.width * scale));
  const height = Math.max(1, Math.round(view.height * scale));
  const limit = gl.capabilities.maxTextureSize;
  if (width > limit || height > limit) {
    throw new RangeError(
      `toPNG: a ${width} x ${height} picture is larger than this GPU draws (${limit} pixels a side); use a smaller scale`,
    );
  }
  const samples = gl.getContext().getContextAttributes()?.antialias ? 4 : 0;
  const target = new WebGLRenderTarget(width, height, { samples });
  const previousTarget = gl.getRenderTarget();
  // Sizes in pixels (points) scale with the picture.
  const inPixels = UNIFORM_TABLE.filter((entry) => entry.inPixels).map((entry) => ({
    uniform: uniforms[entry.name] as IUniform<number>,
    drawn: uniforms[entry.name]?.value as number,
  }));
  const data = new Uint8Array(width * height * 4);
  try {
    for (const { uniform, drawn } of inPixels) uniform.value = drawn * scale;
    fitCamera(camera, width, height);
    gl.setRenderTarget(target);
    gl.render(scene, camera);
    gl.readRenderTargetPixels(target, 0, 0, width, height, data);
  } finally {
    for (const { uniform, drawn } of inPixels) uniform.value = drawn;
    gl.setRenderTarget(previousTarget);
    target.dispose();
    fitCamera(camera, view.width, view.height);
  }
  // WebGL reads the bottom row first.
  const image = new Uint8ClampedArray(width * height * 4);
  const row = width * 4;
  for (let y = 0; y < height; y++) image.set(data.subarray((height - 1 - y) * row, (height - y) * row), y * row);
  return { width, height, data: image, pixelRatio: view.pixelRatio * scale };
}
