// The browser page of bench/loadPaths.mjs: loadMesh from the package (by its name, as users call it) on files that
// need the new paths, Draco above all (its decoder is fetched, compiled and started in a worker on the first load of a
// page). One page per file: `first` is that first load, `warm` the loads after it.
import { loadMesh } from 'shading-viewports';

/** Milliseconds of the first load on this page and of the loads after it. */
export interface LoadPathSamples {
  first: number;
  warm: number[];
  triangles: number;
}

declare global {
  interface Window {
    loadPathsBench: { run(urls: string[], rounds: number): Promise<LoadPathSamples> };
  }
}

async function run(urls: string[], rounds: number): Promise<LoadPathSamples> {
  // Several URLs are several files of one mesh, fetched before the clock starts; one URL is loaded by its URL.
  const files =
    urls.length > 1
      ? await Promise.all(
          urls.map(
            async (url) => new File([await (await fetch(url)).arrayBuffer()], url.slice(url.lastIndexOf('/') + 1)),
          ),
        )
      : null;
  const load = async () => {
    const geometry = await loadMesh(files ?? (urls[0] as string));
    const index = geometry.getIndex();
    const triangles = (index ? index.count : geometry.getAttribute('position').count) / 3;
    geometry.dispose();
    return triangles;
  };
  let start = performance.now();
  const triangles = await load();
  const first = performance.now() - start;
  const warm: number[] = [];
  for (let r = 0; r < rounds; r++) {
    start = performance.now();
    await load();
    warm.push(performance.now() - start);
  }
  return { first, warm, triangles };
}

window.loadPathsBench = { run };
