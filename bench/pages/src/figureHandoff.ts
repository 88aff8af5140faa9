// The hand-off of one three-view figure's frame, on a bare page (no React): the three models' views of a sphere drawn
// and put on three visible canvases in one of three ways, and one pixel of each canvas read back (which waits for the
// GPU to finish). `own`: a WebGL canvas and context per view, as the baseline page draws (the mesh uploaded three
// times). `copy`: one context on a canvas outside the document draws each view in turn, and drawImage copies it into
// the view's 2D canvas (the component where OffscreenCanvas cannot transfer). `transfer`: one context on an
// OffscreenCanvas of the view's size draws each view in turn, and its picture is handed whole to the view's canvas
// (transferToImageBitmap into a `bitmaprenderer` context; the component where the browser can). Each variant runs in
// blocks of frames (one untimed frame first, each frame in its own animation frame), the blocks alternating.
import type { WebGLRenderer } from 'three';
import { Quaternion, Vector3 } from 'three';
import { KEY_ROTATION_RADIANS } from '../../../packages/shading-viewports/src/core/viewConstants';
import { benchSphere } from './benchMeshes';
import { createBareRenderer, createBareScene, tableUniforms, type BareScene } from './bareScene';
import { readPixel } from './syncFrame';

/** What the runner asks for. */
export interface FigureHandoffOptions {
  triangles: number;
  /** Each view's size in device pixels (square). */
  size: number;
  /** Timed frames per variant. */
  frames: number;
}

export type FigureVariant = 'own' | 'copy' | 'transfer';
const VARIANTS: readonly FigureVariant[] = ['own', 'copy', 'transfer'];
const MODELS = ['flat', 'gouraud', 'phong'] as const;
const BLOCK = 5;
const Y_AXIS = new Vector3(0, 1, 0);
const nextFrame = () => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));

/** Frame times (ms, first draw to the last pixel read back) per variant, and frames whose pixels differed. */
export interface FigureHandoffSamples {
  triangles: number;
  size: number;
  samples: Record<FigureVariant, number[]>;
  pixelMismatches: number;
}

async function run(options: FigureHandoffOptions): Promise<FigureHandoffSamples> {
  const { size } = options;
  const mesh = benchSphere(options.triangles);
  const css = size / window.devicePixelRatio;
  const uniforms = tableUniforms();
  const renderers: WebGLRenderer[] = [];
  const elements: HTMLCanvasElement[] = [];
  const canvas = (visible: boolean) => {
    const c = document.createElement('canvas');
    c.width = size;
    c.height = size;
    if (visible) {
      c.style.width = `${css}px`;
      c.style.height = `${css}px`;
      document.body.appendChild(c);
      elements.push(c);
    }
    return c;
  };
  const renderer = (target: HTMLCanvasElement | OffscreenCanvas) => {
    const r = createBareRenderer(target as HTMLCanvasElement, css, css);
    renderers.push(r);
    return r;
  };
  const scenes: Record<FigureVariant, BareScene[]> = {
    own: MODELS.map((m) => createBareScene(m, mesh, uniforms)),
    copy: MODELS.map((m) => createBareScene(m, mesh, uniforms)),
    transfer: MODELS.map((m) => createBareScene(m, mesh, uniforms)),
  };
  const ownCanvases = MODELS.map(() => canvas(true));
  const ownRenderers = ownCanvases.map(renderer);
  const copySource = canvas(false);
  const copyRenderer = renderer(copySource);
  const copyCanvases = MODELS.map(() => canvas(true));
  const copyContexts = copyCanvases.map((c) => c.getContext('2d')!);
  const transferSource = new OffscreenCanvas(size, size);
  const transferRenderer = renderer(transferSource);
  const transferCanvases = MODELS.map(() => canvas(true));
  const transferContexts = transferCanvases.map((c) => c.getContext('bitmaprenderer')!);
  const draw: Record<FigureVariant, () => (number[] | null)[]> = {
    own: () => {
      ownRenderers.forEach((r, i) => r.render(scenes.own[i]!.scene, scenes.own[i]!.camera));
      return ownCanvases.map((c) => readPixel(c));
    },
    copy: () => {
      scenes.copy.forEach((s, i) => {
        copyRenderer.render(s.scene, s.camera);
        copyContexts[i]!.globalCompositeOperation = 'copy';
        copyContexts[i]!.drawImage(copySource, 0, 0);
      });
      return copyCanvases.map((c) => readPixel(c));
    },
    transfer: () => {
      scenes.transfer.forEach((s, i) => {
        transferRenderer.render(s.scene, s.camera);
        transferContexts[i]!.transferFromImageBitmap(transferSource.transferToImageBitmap());
      });
      return transferCanvases.map((c) => readPixel(c));
    },
  };
  const samples: Record<FigureVariant, number[]> = { own: [], copy: [], transfer: [] };
  let pixelMismatches = 0;
  const blocks = Math.ceil(options.frames / BLOCK);
  // Block 0 is untimed: programs compiled, buffers uploaded, canvases allocated.
  for (let block = 0; block <= blocks; block++) {
    const shown: Partial<Record<FigureVariant, string>> = {};
    for (let k = 0; k < VARIANTS.length; k++) {
      const variant = VARIANTS[(k + block) % VARIANTS.length]!;
      for (let frame = 0; frame <= BLOCK; frame++) {
        // Every variant is turned the same, so that the last frames of a block show the same picture.
        const delta = new Quaternion().setFromAxisAngle(
          Y_AXIS,
          frame === BLOCK ? 0 : KEY_ROTATION_RADIANS * (frame % 2 ? 1 : -1),
        );
        for (const s of scenes[variant]) s.group.quaternion.premultiply(delta).normalize();
        await nextFrame();
        const start = performance.now();
        const pixels = draw[variant]();
        const ms = performance.now() - start;
        if (block > 0 && frame > 0) samples[variant].push(ms);
        if (frame === BLOCK) shown[variant] = JSON.stringify(pixels);
      }
    }
    if (block > 0 && new Set(Object.values(shown)).size !== 1) pixelMismatches++;
  }
  for (const scene of Object.values(scenes).flat()) scene.material.dispose();
  for (const r of renderers) {
    r.dispose();
    r.forceContextLoss();
  }
  for (const element of elements) element.remove();
  mesh.dispose();
  return { triangles: options.triangles, size, samples, pixelMismatches };
}

declare global {
  interface Window {
    figureHandoffBench: { run: typeof run };
  }
}

window.figureHandoffBench = { run };
