import type { RawMesh } from './buildGeometry';
import type { CourseJsonReply, CourseJsonRequest } from './courseJsonMessages';
import { MeshError } from './MeshError';

/** Files at least this large are parsed in a worker; smaller ones parse faster than a worker starts. */
export const OFF_THREAD_BYTES = 1_000_000;

/**
 * Parses and validates course JSON in a Web Worker. Resolves to the arrays, or to the bytes when the file is another
 * JSON format or no worker can run here (no Worker in Node, or a Content-Security-Policy that forbids blob: workers):
 * the caller then parses on the main thread. Rejects with the MeshError the file deserves.
 */
export async function readCourseJsonOffThread(
  request: CourseJsonRequest,
  signal?: AbortSignal,
): Promise<{ raw: RawMesh } | { bytes: ArrayBuffer }> {
  if (typeof Worker === 'undefined') return { bytes: request.bytes };
  let worker: Worker;
  try {
    // Inlined by the build into a blob: URL, so no bundler or server set-up is needed by users.
    const { default: CourseJsonWorker } = await import('./courseJson.worker?worker&inline');
    worker = new CourseJsonWorker();
  } catch {
    return { bytes: request.bytes };
  }
  return new Promise((resolve, reject) => {
    let settled = false;
    const finish = (action: () => void) => {
      if (settled) return;
      settled = true;
      signal?.removeEventListener('abort', onAbort);
      worker.terminate();
      action();
    };
    const onAbort = () => finish(() => reject(new MeshError('MESH_ABORTED', 'The mesh load was cancelled by a newer one.')));
    signal?.addEventListener('abort', onAbort);
    // A worker that cannot start (blocked by CSP, say) reports an error before any message: parse here instead.
    worker.onerror = (event) => {
      event.preventDefault();
      finish(() => resolve({ bytes: request.bytes }));
    };
    worker.onmessage = ({ data }: MessageEvent<CourseJsonReply>) => {
      if (data.kind === 'mesh') finish(() => resolve({ raw: data.raw }));
      else if (data.kind === 'other') finish(() => resolve({ bytes: data.bytes }));
      else finish(() => reject(new MeshError(data.code, data.message)));
    };
    // Copied, not transferred: if the worker fails to start, the main thread still has the file.
    worker.postMessage(request);
  });
}
