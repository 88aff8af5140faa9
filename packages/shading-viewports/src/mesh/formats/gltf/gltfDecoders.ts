// The decoders of compressed glTF (Draco, meshopt), in a chunk of their own that only a compressed file loads: an
// app that never sees one downloads neither this code, nor three's DRACOLoader, nor any decoder file.
import { LoadingManager } from 'three';
import type { DRACOLoader } from 'three/examples/jsm/loaders/DRACOLoader.js';
import { MeshError } from '../../MeshError';

/**
 * The Draco decoder files shipped in the package's dist/draco/ (the build copies them from three's
 * examples/jsm/libs/draco/gltf/). Written as `new URL('…', import.meta.url)` with a literal path, so an app's bundler
 * (Vite, webpack 5, Rollup, esbuild with a plugin) copies them along; on a plain static server they lie beside this
 * chunk.
 */
function shippedDracoFiles(): { js: string; wasm: string } {
  return {
    js: new URL(/* @vite-ignore */ './draco/draco_wasm_wrapper.js', import.meta.url).href,
    wasm: new URL(/* @vite-ignore */ './draco/draco_decoder.wasm', import.meta.url).href,
  };
}

interface CachedDraco {
  loader: DRACOLoader;
  /** The decoder file that could not be downloaded, once one failed. */
  failed: { url: string } | null;
}

// One Draco loader (and its worker) per decoder folder for the whole page.
const dracoLoaders = new Map<string, Promise<CachedDraco>>();

/**
 * A DRACOLoader whose decoder comes from `dracoPath` (a folder with draco_wasm_wrapper.js and draco_decoder.wasm)
 * or from the shipped copy. Rejects with MESH_PARSE where the decoder cannot run: no Web Worker (outside a browser),
 * no WebAssembly, or a Content-Security-Policy that forbids WebAssembly or blob: workers, each saying what to allow.
 */
export async function dracoLoader(label: string, dracoPath: string | undefined): Promise<CachedDraco> {
  if (typeof Worker === 'undefined') {
    throw new MeshError(
      'MESH_PARSE',
      `${label} is Draco-compressed, and decoding it needs a Web Worker, which this environment does not have (it is not a browser).`,
    );
  }
  const wasm = wasmState();
  if (wasm !== 'ok')
    throw new MeshError(
      'MESH_PARSE',
      `${label} is Draco-compressed, ${wasmSentence(wasm)} Allow it, or use a copy of the file without Draco compression.`,
    );
  if (!(await blobWorkersAllowed())) {
    throw new MeshError(
      'MESH_PARSE',
      `${label} is Draco-compressed, and this page's Content-Security-Policy does not let the Draco decoder start its worker from a blob: URL: add blob: to worker-src (or to script-src when there is no worker-src). Or use a copy of the file without Draco compression.`,
    );
  }
  const key = dracoPath ?? '';
  let cached = dracoLoaders.get(key);
  if (!cached) {
    cached = (async () => {
      const { DRACOLoader } = await import('three/examples/jsm/loaders/DRACOLoader.js');
      const entry: CachedDraco = { loader: null as unknown as DRACOLoader, failed: null };
      const manager = new LoadingManager();
      manager.onError = (url) => {
        entry.failed = { url };
      };
      if (!dracoPath) {
        const files = shippedDracoFiles();
        // DRACOLoader asks for its files by these names under its decoder path (three's own folder by default);
        // the names are mapped onto the shipped copy, which also works with three versions whose loader takes no
        // per-file paths.
        manager.setURLModifier((url) =>
          url.endsWith('draco_wasm_wrapper.js') ? files.js : url.endsWith('draco_decoder.wasm') ? files.wasm : url,
        );
      }
      const loader = new DRACOLoader(manager);
      loader.setDecoderPath(dracoPath ? (dracoPath.endsWith('/') ? dracoPath : `${dracoPath}/`) : './');
      loader.setWorkerLimit(1);
      entry.loader = loader;
      return entry;
    })();
    dracoLoaders.set(key, cached);
  }
  return cached;
}

/** The MESH_PARSE error for a Draco decoder file that could not be downloaded; forgets the loader so a retry starts afresh. */
export function dracoDownloadError(
  label: string,
  dracoPath: string | undefined,
  failed: { url: string },
  reason: string,
): MeshError {
  dracoLoaders.delete(dracoPath ?? '');
  const where = dracoPath
    ? `Check that the folder dracoPath = "${dracoPath}" holds draco_wasm_wrapper.js and draco_decoder.wasm (copies are in the package's dist/draco/, and in three's examples/jsm/libs/draco/gltf/)`
    : `Serve the package's dist/draco/ folder beside its code, or set dracoPath to a folder that holds draco_wasm_wrapper.js and draco_decoder.wasm`;
  return new MeshError(
    'MESH_PARSE',
    `${label} is Draco-compressed, and the Draco decoder could not be downloaded from "${failed.url}" (${reason}). ${where}; a Content-Security-Policy must allow that URL in connect-src.`,
  );
}

/**
 * three's meshopt decoder, ready to use. Rejects with MESH_PARSE where WebAssembly cannot run (none, or forbidden by
 * a Content-Security-Policy), before the decoder module is even loaded: it compiles its WebAssembly on import.
 */
export async function meshoptDecoder(
  label: string,
): Promise<typeof import('three/examples/jsm/libs/meshopt_decoder.module.js').MeshoptDecoder> {
  const wasm = wasmState();
  if (wasm !== 'ok')
    throw new MeshError(
      'MESH_PARSE',
      `${label} is meshopt-compressed (EXT_meshopt_compression), ${wasmSentence(wasm)} Allow it, or use a copy of the file without meshopt compression.`,
    );
  const { MeshoptDecoder } = await import('three/examples/jsm/libs/meshopt_decoder.module.js');
  await MeshoptDecoder.ready;
  return MeshoptDecoder;
}

/** The smallest WebAssembly module: the magic number and version 1. */
const EMPTY_MODULE = new Uint8Array([0x00, 0x61, 0x73, 0x6d, 0x01, 0x00, 0x00, 0x00]);

/** Whether WebAssembly can be compiled here: 'ok', 'missing' (no WebAssembly at all) or 'forbidden' (a CSP refuses it). */
function wasmState(): 'ok' | 'missing' | 'forbidden' {
  if (typeof WebAssembly !== 'object' || typeof WebAssembly.Module !== 'function') return 'missing';
  try {
    new WebAssembly.Module(EMPTY_MODULE);
    return 'ok';
  } catch {
    // A Content-Security-Policy without 'wasm-unsafe-eval' (or 'unsafe-eval') in script-src refuses every compile.
    return 'forbidden';
  }
}

function wasmSentence(state: 'missing' | 'forbidden'): string {
  return state === 'missing'
    ? 'and its decoder needs WebAssembly, which this browser does not have.'
    : "and its decoder needs WebAssembly, which this page's Content-Security-Policy forbids: add 'wasm-unsafe-eval' to script-src.";
}

let blobWorkers: Promise<boolean> | null = null;

/** Whether a worker started from a blob: URL runs here (a Content-Security-Policy can refuse it); asked once per page. */
function blobWorkersAllowed(): Promise<boolean> {
  blobWorkers ??= new Promise<boolean>((resolve) => {
    let url = '';
    let worker: Worker | null = null;
    const finish = (ok: boolean) => {
      worker?.terminate();
      if (url) URL.revokeObjectURL(url);
      resolve(ok);
    };
    try {
      url = URL.createObjectURL(new Blob(['postMessage(0)'], { type: 'text/javascript' }));
      worker = new Worker(url);
      worker.onmessage = () => finish(true);
      worker.onerror = (event) => {
        event.preventDefault();
        finish(false);
      };
    } catch {
      finish(false);
    }
  });
  return blobWorkers;
}
