// The bare three.js page, no React: the same three ShaderMaterials from the package's GLSL (SHADER_SOURCES), the
// uniform defaults of UNIFORM_TABLE, GLSL3, the camera of viewConstants, three 400×400 canvases with the renderer
// options r3f gives the component (antialias on, alpha, high-performance, linear output, no tone mapping), the mesh
// centred and scaled to a unit bounding sphere as the component does (all in bareScene.ts). It draws on demand, like
// frameloop="demand": once when mounted, and once per arrow key in one animation frame for all three canvases; a prop
// change (the light position, `propFrame`) writes the shared uniform and draws all three at once, in the same task.
import './instrumentWebGL';
import './countGeometries';
import { Quaternion, Vector3, type BufferGeometry, type IUniform, type WebGLRenderer } from 'three';
import { KEY_ROTATION_RADIANS } from '../../../packages/shading-viewports/src/core/viewConstants';
import { DEFAULT_MODELS } from '../../../packages/shading-viewports/src/models/shadingModels';
import { createBareRenderer, createBareScene, tableUniforms, type BareScene } from './bareScene';
import { benchSphere, triangleCount } from './benchMeshes';
import { CANVAS_SIZE, type BenchPage, type MountResult } from './benchTypes';
import { geometryCounters, resetGeometryCounts } from './countGeometries';
import { resetDraws, webglCounters } from './instrumentWebGL';
import { contextAttributesOf, whenReadyAndDrawn } from './syncFrame';
import { sharedDriver } from './sharedDriver';
import { lightPositionForStep } from './propSteps';

interface View extends BareScene {
  renderer: WebGLRenderer;
}

const host = document.getElementById('root') as HTMLElement;
host.style.display = 'flex';
host.style.gap = '2px';
let geometry: BufferGeometry | null = null;
let views: View[] = [];
let uniforms: Record<string, IUniform> | null = null;
let readyCount = 0;
let pending = false;
const readyWaiters: (() => void)[] = [];

function renderAll(): void {
  for (const view of views) view.renderer.render(view.scene, view.camera);
  host.setAttribute('data-ready', 'true');
  readyCount++;
  for (const wake of readyWaiters.splice(0)) wake();
}

const Y_AXIS = new Vector3(0, 1, 0);

function onKeyDown(event: KeyboardEvent): void {
  if (event.key !== 'ArrowRight') return;
  event.preventDefault();
  // The component's store: delta · current, normalised, the same for every view when linked.
  const delta = new Quaternion().setFromAxisAngle(Y_AXIS, KEY_ROTATION_RADIANS);
  for (const view of views) view.group.quaternion.premultiply(delta).normalize();
  host.setAttribute('data-ready', 'false');
  if (pending) return;
  pending = true;
  requestAnimationFrame(() => {
    pending = false;
    renderAll();
  });
}

const bench: BenchPage = {
  kind: 'baseline',
  makeMesh(triangles) {
    geometry = benchSphere(triangles);
    return { triangles: triangleCount(geometry), vertices: geometry.getAttribute('position').count };
  },
  async mount(): Promise<MountResult> {
    if (!geometry) throw new Error('makeMesh first');
    const mesh = geometry;
    const start = performance.now();
    host.setAttribute('data-ready', 'false');
    const drawn = whenReadyAndDrawn(host, start);
    mesh.computeBoundingSphere();
    const shared = tableUniforms();
    uniforms = shared;
    views = DEFAULT_MODELS.map((model) => {
      const canvas = document.createElement('canvas');
      canvas.style.width = `${CANVAS_SIZE}px`;
      canvas.style.height = `${CANVAS_SIZE}px`;
      canvas.tabIndex = 0;
      host.appendChild(canvas);
      const renderer = createBareRenderer(canvas, CANVAS_SIZE, CANVAS_SIZE);
      canvas.addEventListener('keydown', onKeyDown);
      return { renderer, ...createBareScene(model, mesh, shared) };
    });
    renderAll();
    const frame = await drawn;
    return {
      ...frame,
      canvases: views.map((v) => ({ width: v.renderer.domElement.width, height: v.renderer.domElement.height })),
      contextAttributes: contextAttributesOf(host),
    };
  },
  ...sharedDriver(host),
  propFrame(step) {
    if (!uniforms) throw new Error('mount first');
    const start = performance.now();
    const drawn = whenReadyAndDrawn(host, start);
    host.setAttribute('data-ready', 'false');
    (uniforms.uLightPosition!.value as Vector3).set(...lightPositionForStep(step));
    renderAll();
    return drawn;
  },
  unmount() {
    for (const view of views) {
      view.material.dispose();
      view.renderer.dispose();
      view.renderer.forceContextLoss();
      view.renderer.domElement.remove();
    }
    views = [];
  },
  counters() {
    return { webgl: { ...webglCounters }, geometries: geometryCounters(), profilerCommits: 0, readyCount };
  },
  resetCounters() {
    resetDraws();
    resetGeometryCounts();
  },
  waitReadyCount(count, timeoutMs) {
    if (readyCount > count) return Promise.resolve(readyCount);
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => reject(new Error(`no frame within ${timeoutMs} ms`)), timeoutMs);
      readyWaiters.push(() => {
        clearTimeout(timer);
        resolve(readyCount);
      });
    });
  },
};
window.bench = bench;
