// The page-wide mesh holds: one load per key for every holder, freed (and its load aborted) with the last release.
import { BufferGeometry, Vector3 } from 'three';
import { describe, expect, it, vi } from 'vitest';
import { holdMesh, sharedMeshKey } from '../../packages/shading-viewports/src/cache/sharedMeshes';
import type { NormalizedMesh } from '../../packages/shading-viewports/src/store/createShadingStore';

function meshLoader() {
  const geometry = new BufferGeometry();
  const dispose = vi.spyOn(geometry, 'dispose');
  let resolve: (mesh: NormalizedMesh) => void = () => undefined;
  let reject: (error: Error) => void = () => undefined;
  const signals: AbortSignal[] = [];
  const load = vi.fn((signal: AbortSignal) => {
    signals.push(signal);
    return new Promise<NormalizedMesh>((res, rej) => {
      resolve = res;
      reject = rej;
    });
  });
  return {
    geometry,
    dispose,
    load,
    signals,
    resolve: () => resolve({ geometry, center: new Vector3(), scale: 1 }),
    reject: (e: Error) => reject(e),
  };
}

const settle = () => new Promise((r) => setTimeout(r, 0));

describe('holdMesh', () => {
  it('loads a key once for every holder and frees it with the last release only', async () => {
    const loader = meshLoader();
    const key = sharedMeshKey('https://example.org/a.obj', { allowPoints: true });
    const a = holdMesh(key, loader.load, () => undefined);
    const b = holdMesh(key, loader.load, () => undefined);
    expect(loader.load).toHaveBeenCalledTimes(1);
    loader.resolve();
    expect(await a.mesh).toBe(await b.mesh);
    a.release();
    a.release(); // a second release of the same hold counts once
    await settle();
    expect(loader.dispose).not.toHaveBeenCalled();
    b.release();
    await settle();
    expect(loader.dispose).toHaveBeenCalledTimes(1);
    // Released: the next holder loads again.
    const again = meshLoader();
    holdMesh(key, again.load, () => undefined).release();
    expect(again.load).toHaveBeenCalledTimes(1);
  });

  it('aborts a load nobody holds any more, and frees what it brings anyway', async () => {
    const loader = meshLoader();
    const hold = holdMesh(sharedMeshKey('teapot', {}), loader.load, () => undefined);
    hold.release();
    expect(loader.signals[0]?.aborted).toBe(true);
    loader.resolve();
    await settle();
    expect(loader.dispose).toHaveBeenCalledTimes(1);
  });

  it('keeps no failed load: the next holder tries again', async () => {
    const key = sharedMeshKey('missing.json', {});
    const failing = meshLoader();
    const first = holdMesh(key, failing.load, () => undefined);
    failing.reject(new Error('404'));
    await expect(first.mesh).rejects.toThrow('404');
    const retry = meshLoader();
    holdMesh(key, retry.load, () => undefined);
    expect(retry.load).toHaveBeenCalledTimes(1);
  });

  it('does not share a mesh without a key, nor keys with other load options or other URLs', () => {
    const loader = meshLoader();
    holdMesh(null, loader.load, () => undefined);
    holdMesh(null, loader.load, () => undefined);
    expect(loader.load).toHaveBeenCalledTimes(2);
    expect(sharedMeshKey('a.obj', { creaseAngle: 30 })).not.toBe(sharedMeshKey('a.obj', { creaseAngle: 60 }));
    expect(sharedMeshKey('https://example.org/x/a.obj', {})).not.toBe(sharedMeshKey('https://example.org/y/a.obj', {}));
    expect(sharedMeshKey('https://example.org/x/../a.obj', {})).toBe(sharedMeshKey('https://example.org/a.obj', {}));
  });

  it('tells every holder the progress of the one load', () => {
    const seen: string[] = [];
    let report: (p: { phase: 'download'; loaded: number }) => void = () => undefined;
    const load = (_signal: AbortSignal, onProgress: (p: { phase: 'download'; loaded: number }) => void) => {
      report = onProgress;
      return new Promise<NormalizedMesh>(() => undefined);
    };
    const key = sharedMeshKey('big.ply', {});
    const a = holdMesh(key, load, (p) => seen.push(`a${p.loaded}`));
    holdMesh(key, load, (p) => seen.push(`b${p.loaded}`));
    report({ phase: 'download', loaded: 5 });
    a.release();
    report({ phase: 'download', loaded: 9 });
    expect(seen).toEqual(['a5', 'b5', 'b9']);
  });
});
