import type { RawMesh } from '../../build/buildGeometry';
import type { CourseJsonReply, CourseJsonRequest } from './courseJsonMessages';
import { MeshError } from '../../MeshError';

/** Files at least this large are parsed in a worker; smaller ones parse faster than a worker starts. */
export const OFF_THREAD_BYTES = 1_000_000;

/**
 * Parses and validates course JSON in a Web Worker. Resolves to the arrays, or to the bytes when the file is another
 * JSON format or no worker can run here (no Worker in Node, or a Content-Security-Policy that forbids blob: workers):
 * the caller then parses on the main thread. Rejects with the MeshError the file deserves. The bytes are moved to
 * the worker (the caller must not use them afterwards, except as returned).
 */
export async function readCourseJsonOffThread(
  request: CourseJsonRequest,
  signal?: AbortSignal,
): Promise<{ raw: RawMesh } | { bytes: ArrayBuffer }> {
  if (typeof Worker === 'undefined') return { bytes: request.bytes };
  const worker = await startedWorker();
  if (!worker) return { bytes: request.bytes };
  return new Promise((resolve, reject) => {
    let settled = false;
    const finish = (action: () => void) => {
      if (settled) return;
      settled = true;
      signal?.removeEventListener('abort', onAbort);
      worker.onmessage = null;
      worker.onerror = null;
      action();
    };
    const onAbort = () => {
      // The worker may be deep in JSON.parse: drop it rather than wait; the next load starts another.
      worker.terminate();
      if (shared === worker) shared = null;
      finish(() => reject(new MeshError('MESH_ABORTED', 'The mesh load was cancelled by a newer one.')));
    };
    signal?.addEventListener('abort', onAbort);
    worker.onmessage = ({ data }: MessageEvent<CourseJsonReply>) => {
      if (data.kind === 'mesh') finish(() => resolve({ raw: data.raw }));
      else if (data.kind === 'other') finish(() => resolve({ bytes: data.bytes }));
      else finish(() => reject(new MeshError(data.code, data.message)));
    };
    worker.onerror = (event) => {
      event.preventDefault();
      worker.terminate();
      if (shared === worker) shared = null;
      finish(() =>
        reject(
          new MeshError('MESH_PARSE', `The mesh could not be read: ${event.message || 'the parsing worker failed'}.`),
        ),
      );
    };
    // The worker has answered a ping, so it runs: the bytes can be moved to it, not copied (56 MB at 1M triangles).
    worker.postMessage(request, [request.bytes]);
  });
}

// One worker serves every load of the page (loads of one instance never overlap: a newer one aborts the older).
let shared: Worker | null = null;
let starting: Promise<Worker | null> | null = null;

/** The page's parsing worker, started once; null where none can run (no Worker, or a CSP that forbids blob:). */
function startedWorker(): Promise<Worker | null> {
  if (shared) return Promise.resolve(shared);
  starting ??= (async () => {
    let worker: Worker;
    try {
      // Inlined by the build into a blob: URL, so no bundler or server set-up is needed by users.
      const { default: CourseJsonWorker } = await import('./courseJson.worker?worker&inline');
      worker = new CourseJsonWorker();
    } catch {
      return null;
    }
    // A worker blocked by a Content-Security-Policy reports an error instead of answering.
    const alive = await new Promise<boolean>((resolve) => {
      worker.onmessage = ({ data }: MessageEvent<CourseJsonReply | { kind: 'pong' }>) => resolve(data.kind === 'pong');
      worker.onerror = (event) => {
        event.preventDefault();
        resolve(false);
      };
      worker.postMessage({ kind: 'ping' });
    });
    worker.onmessage = null;
    worker.onerror = null;
    if (!alive) {
      worker.terminate();
      return null;
    }
    shared = worker;
    return worker;
  })().finally(() => {
    starting = null;
  });
  return starting;
}
