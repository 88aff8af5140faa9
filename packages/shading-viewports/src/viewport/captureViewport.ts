import { PerspectiveCamera, WebGLRenderTarget, type Camera, type Scene, type WebGLRenderer } from 'three';
import type { CapturedImage } from '../store/createShadingStore';
import type { ShadingUniforms } from '../store/shadingUniforms';

/**
 * Draws into exactly the pixels the canvas has. three sizes the canvas to floor(CSS size × pixel ratio) but the
 * viewport to round(CSS size × pixel ratio), and r3f gives the camera the CSS aspect: at a fractional CSS size the
 * picture was shifted by up to half a pixel and cut at one side. Here the viewport is the drawing buffer, and the
 * aspect is that of its pixels, so the picture is the one the reference renderer draws at the canvas's resolution.
 */
export function fitToDrawingBuffer(gl: WebGLRenderer, camera: Camera, width: number, height: number): void {
  const ratio = gl.getPixelRatio();
  gl.setViewport(0, 0, width / ratio, height / ratio);
  if (camera instanceof PerspectiveCamera && camera.aspect !== width / height) {
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
  }
}

/**
 * Draws the viewport again into a render target of `scale` × its canvas resolution and reads it back at once (the
 * canvas itself keeps no picture: preserveDrawingBuffer is off), with the canvas's antialiasing.
 */
export function captureViewport(gl: WebGLRenderer, scene: Scene, camera: Camera, uniforms: ShadingUniforms, scale: number): CapturedImage {
  const width = Math.max(1, Math.round(gl.domElement.width * scale));
  const height = Math.max(1, Math.round(gl.domElement.height * scale));
  const limit = gl.capabilities.maxTextureSize;
  if (width > limit || height > limit) {
    throw new RangeError(`toPNG: a ${width} x ${height} picture is larger than this GPU draws (${limit} pixels a side); use a smaller scale`);
  }
  const samples = gl.getContext().getContextAttributes()?.antialias ? 4 : 0;
  const target = new WebGLRenderTarget(width, height, { samples });
  const previousTarget = gl.getRenderTarget();
  const drawnSize = uniforms.uPointSize.value;
  const data = new Uint8Array(width * height * 4);
  try {
    // Points are sized in pixels: scale them with the picture.
    uniforms.uPointSize.value = drawnSize * scale;
    fitToDrawingBuffer(gl, camera, width, height);
    gl.setRenderTarget(target);
    gl.render(scene, camera);
    gl.readRenderTargetPixels(target, 0, 0, width, height, data);
  } finally {
    uniforms.uPointSize.value = drawnSize;
    gl.setRenderTarget(previousTarget);
    target.dispose();
    fitToDrawingBuffer(gl, camera, gl.domElement.width, gl.domElement.height);
  }
  // WebGL reads the bottom row first.
  const image = new Uint8ClampedArray(width * height * 4);
  const row = width * 4;
  for (let y = 0; y < height; y++) image.set(data.subarray((height - 1 - y) * row, (height - y) * row), y * row);
  return { width, height, data: image, pixelRatio: gl.getPixelRatio() * scale };
}
