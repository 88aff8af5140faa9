// The component benchmark page: `<ShadingViewports>` imported by its package name (the built dist), in a container
// sized so that each of its three canvases is 400×400 beside its 280-pixel panel, inside a React `<Profiler>`.
import { Profiler, type ProfilerOnRenderCallback } from 'react';
import type { Root } from 'react-dom/client';
import { ShadingViewports, type LightInput } from 'shading-viewports';
import type { BufferGeometry } from 'three';
import { benchSphere, triangleCount } from './benchMeshes';
import { CANVAS_SIZE, type BenchPage, type MountResult, type PageCounters } from './benchTypes';
import { geometryCounters, resetGeometryCounts } from './countGeometries';
import { resetDraws, webglCounters } from './instrumentWebGL';
import { contextAttributesOf, whenReadyAndDrawn } from './syncFrame';
import { sharedDriver } from './sharedDriver';
import { lightPositionForStep } from './propSteps';

const PANEL_WIDTH = 280; // the component's panel column
const GAP = 2; // the component's gap between viewports

/** Puts the component page's `window.bench` in place, rendering with the given `createRoot`. */
export function startComponentPage(createRoot: (container: Element) => Root, extra: Partial<BenchPage> = {}): void {
  const host = document.getElementById('root') as HTMLElement;
  host.style.width = `${3 * CANVAS_SIZE + 2 * GAP + PANEL_WIDTH}px`;
  host.style.height = `${CANVAS_SIZE}px`;
  // `?controls=0` hides the panel, to tell the panel's cost from the canvases' (the runner's panel-less variant).
  const controls = new URLSearchParams(window.location.search).get('controls') !== '0';
  let root: Root | null = null;
  let geometry: BufferGeometry | null = null;
  let profilerCommits = 0;
  let readyCount = 0;
  const readyWaiters: (() => void)[] = [];

  const onRender: ProfilerOnRenderCallback = () => {
    profilerCommits++;
  };
  const onReady = () => {
    readyCount++;
    for (const wake of readyWaiters.splice(0)) wake();
  };
  // The one tree every render gives: only the light changes (undefined: the default light).
  const render = (target: Root, mesh: BufferGeometry, light?: LightInput) =>
    target.render(
      <Profiler id="shading-viewports" onRender={onRender}>
        <ShadingViewports mesh={mesh} linked controls={controls} onReady={onReady} {...(light && { light })} />
      </Profiler>,
    );

  const bench: BenchPage = {
    kind: 'component',
    makeMesh(triangles) {
      geometry = benchSphere(triangles);
      return { triangles: triangleCount(geometry), vertices: geometry.getAttribute('position').count };
    },
    async mount(): Promise<MountResult> {
      if (!geometry) throw new Error('makeMesh first');
      const start = performance.now();
      const drawn = whenReadyAndDrawn(host, start);
      root = createRoot(host);
      render(root, geometry);
      const frame = await drawn;
      const canvases = Array.from(host.querySelectorAll('canvas')).map((c) => ({ width: c.width, height: c.height }));
      return { ...frame, canvases, contextAttributes: contextAttributesOf(host) };
    },
    ...sharedDriver(host),
    propFrame(step) {
      if (!root || !geometry) throw new Error('mount first');
      const start = performance.now();
      const drawn = whenReadyAndDrawn(host, start);
      // As an app changes a prop: the same tree rendered again with the new value (React schedules the commit).
      render(root, geometry, { position: lightPositionForStep(step) });
      return drawn;
    },
    unmount() {
      root?.unmount();
      root = null;
    },
    counters(): PageCounters {
      return { webgl: { ...webglCounters }, geometries: geometryCounters(), profilerCommits, readyCount };
    },
    resetCounters() {
      resetDraws();
      resetGeometryCounts();
      profilerCommits = 0;
    },
    waitReadyCount(count, timeoutMs) {
      if (readyCount > count) return Promise.resolve(readyCount);
      return new Promise((resolve, reject) => {
        const timer = setTimeout(() => reject(new Error(`onReady not called within ${timeoutMs} ms`)), timeoutMs);
        readyWaiters.push(() => {
          clearTimeout(timer);
          resolve(readyCount);
        });
      });
    },
    ...extra,
  };
  window.bench = bench;
}
