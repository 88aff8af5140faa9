// The browser parse page: loadMesh from the package (by its name, as users call it; files of 1 MB or more are
// parsed in its worker) on a course-JSON file's bytes, against JSON.parse of the same text alone, on the main thread.
// Static imports are evaluated first, but Worker is only looked up when loadMesh runs, after the line below.
import './countGeometries';
import { loadMesh } from 'shading-viewports';
import { geometryCounters, resetGeometryCounts } from './countGeometries';

// `?worker=0` takes Worker away, so loadMesh parses big files on the main thread, as where no worker can start: the
// difference from the default run is the cost of the off-thread path (copy to the worker, start-up, copy back).
if (new URLSearchParams(window.location.search).get('worker') === '0') {
  (window as unknown as { Worker: undefined }).Worker = undefined;
}
/** Timings (ms) per round of each operation, and the geometries one load makes. */
export interface BrowserParseSamples {
  bytes: number;
  jsonParse: number[];
  loadMeshBytes: number[];
  geometriesPerLoad: number;
}

declare global {
  interface Window {
    parseBench: { run(url: string, rounds: number, perRound: number): Promise<BrowserParseSamples> };
  }
}

async function run(url: string, rounds: number, perRound: number): Promise<BrowserParseSamples> {
  const bytes = await (await fetch(url)).arrayBuffer();
  const text = new TextDecoder().decode(bytes);
  const samples: BrowserParseSamples = {
    bytes: bytes.byteLength,
    jsonParse: [],
    loadMeshBytes: [],
    geometriesPerLoad: 0,
  };
  JSON.parse(text);
  (await loadMesh(bytes.slice(0))).dispose();
  for (let round = 0; round < rounds; round++) {
    let start = performance.now();
    for (let i = 0; i < perRound; i++) JSON.parse(text);
    samples.jsonParse.push((performance.now() - start) / perRound);
    const copies = Array.from({ length: perRound }, () => bytes.slice(0));
    start = performance.now();
    for (const copy of copies) (await loadMesh(copy)).dispose();
    samples.loadMeshBytes.push((performance.now() - start) / perRound);
  }
  resetGeometryCounts();
  (await loadMesh(bytes.slice(0))).dispose();
  samples.geometriesPerLoad = geometryCounters().created;
  return samples;
}

window.parseBench = { run };
