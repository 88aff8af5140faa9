// The cost of handing a frame to a visible canvas, per viewport, on a bare page (no React): one WebGL2 canvas (not in
// the document) with a three renderer draws the Phong view at size×size device pixels in the bottom-left corner of its
// larger drawing buffer, then `drawImage` copies that corner into a visible 2D canvas of size×size, and one pixel of
// the 2D canvas is read back (`handoff`). Against the same render read back from the WebGL canvas itself (`shared`,
// the same frame without the hand-off) and a visible WebGL canvas of its own at size×size (`own`, one context per
// viewport as today). Each frame runs in its own animation frame, the three variants alternating, every variant
// turned the same so that their pixels agree.
import './instrumentWebGL';
import type { WebGLRenderer } from 'three';
import { Quaternion, Vector3 } from 'three';
import { KEY_ROTATION_RADIANS } from '../../../packages/shading-viewports/src/core/viewConstants';
import { benchSphere } from './benchMeshes';
import { createBareRenderer, createBareScene, tableUniforms, type BareScene } from './bareScene';
import { readPixel } from './syncFrame';

/** What the runner asks for. */
export interface HandoffOptions {
  triangles: number;
  /** Viewport sizes in device pixels (square). */
  sizes: number[];
  /** Timed frames per variant and size. */
  frames: number;
  /** The shared WebGL canvas's drawing buffer, device pixels (square), larger than every size. */
  sharedSize: number;
  /** The 2D canvas's `willReadFrequently` (default false, as the component would make it). */
  willReadFrequently?: boolean;
}

/** Frame times (ms, render to read-back) of one viewport size. */
export interface HandoffSamples {
  size: number;
  sharedSize: number;
  own: number[];
  shared: number[];
  handoff: number[];
  /** Frames whose centre pixel differed between the variants (0: the hand-off copies the picture as drawn). */
  pixelMismatches: number;
}

type Variant = 'own' | 'shared' | 'handoff';
const VARIANTS: readonly Variant[] = ['own', 'shared', 'handoff'];
const Y_AXIS = new Vector3(0, 1, 0);
const nextFrame = () => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));

/** Measures every size in turn; each size gets fresh renderers, released afterwards. */
async function run(options: HandoffOptions): Promise<HandoffSamples[]> {
  const mesh = benchSphere(options.triangles);
  const dpr = window.devicePixelRatio;
  const out: HandoffSamples[] = [];
  for (const size of options.sizes) {
    // 0: the shared canvas is the viewport's own size, as the component's is when its viewports have one size (it
    // grows to the largest viewport drawn).
    const sharedSize = options.sharedSize || size;
    if (size > sharedSize) throw new Error(`size ${size} exceeds the shared canvas (${sharedSize})`);
    const css = size / dpr;
    const uniforms = tableUniforms();
    const renderers: WebGLRenderer[] = [];
    const canvas = (visible: boolean) => {
      const c = document.createElement('canvas');
      if (visible) {
        c.style.width = `${css}px`;
        c.style.height = `${css}px`;
        document.body.appendChild(c);
      }
      return c;
    };
    const ownCanvas = canvas(true);
    const own = createBareRenderer(ownCanvas, css, css);
    const glCanvas = canvas(false);
    const shared = createBareRenderer(glCanvas, sharedSize / dpr, sharedSize / dpr);
    // The viewport at the bottom-left, size×size device pixels (three's viewport and scissor count from the bottom).
    shared.setViewport(0, 0, css, css);
    shared.setScissor(0, 0, css, css);
    shared.setScissorTest(true);
    renderers.push(own, shared);
    const visible = canvas(true);
    visible.width = size;
    visible.height = size;
    const ctx = visible.getContext('2d', { willReadFrequently: options.willReadFrequently ?? false });
    if (!ctx) throw new Error('no 2D context');
    const scenes: Record<Variant, BareScene> = {
      own: createBareScene('phong', mesh, uniforms),
      shared: createBareScene('phong', mesh, uniforms),
      handoff: createBareScene('phong', mesh, uniforms),
    };
    const draw: Record<Variant, () => number[] | null> = {
      own: () => {
        own.render(scenes.own.scene, scenes.own.camera);
        return readPixel(ownCanvas);
      },
      shared: () => {
        shared.render(scenes.shared.scene, scenes.shared.camera);
        return readPixel(glCanvas, size >> 1, size >> 1);
      },
      handoff: () => {
        shared.render(scenes.handoff.scene, scenes.handoff.camera);
        ctx.drawImage(glCanvas, 0, glCanvas.height - size, size, size, 0, 0, size, size);
        return readPixel(visible);
      },
    };
    const samples: HandoffSamples = { size, sharedSize, own: [], shared: [], handoff: [], pixelMismatches: 0 };
    // One untimed round compiles the programs and allocates the buffers.
    const rounds = options.frames + 1;
    for (let round = 0; round < rounds; round++) {
      const delta = new Quaternion().setFromAxisAngle(Y_AXIS, KEY_ROTATION_RADIANS);
      for (const variant of VARIANTS) scenes[variant].group.quaternion.premultiply(delta).normalize();
      const order = VARIANTS.map((_, i) => VARIANTS[(i + round) % VARIANTS.length]!);
      const pixels: string[] = [];
      for (const variant of order) {
        await nextFrame();
        const start = performance.now();
        const pixel = draw[variant]();
        const ms = performance.now() - start;
        pixels.push(JSON.stringify(pixel));
        if (round > 0) samples[variant].push(ms);
      }
      if (round > 0 && new Set(pixels).size !== 1) samples.pixelMismatches++;
    }
    for (const scene of Object.values(scenes)) scene.material.dispose();
    for (const renderer of renderers) {
      renderer.dispose();
      renderer.forceContextLoss();
    }
    ownCanvas.remove();
    visible.remove();
    out.push(samples);
  }
  mesh.dispose();
  return out;
}

declare global {
  interface Window {
    handoffBench: { run: typeof run };
  }
}

window.handoffBench = { run };
import './figureHandoff';
