import { MeshError } from '../MeshError';

/** Progress callback of a download: bytes so far and, when the server sent a usable content-length, the total. */
export type DownloadProgress = (p: { phase: 'download'; loaded: number; total?: number }) => void;

/**
 * Downloads a URL with `fetch` (relative URLs resolve against the page), reading the body stream so progress can be
 * reported. Rejects with MESH_FETCH naming the URL and the status, or MESH_ABORTED when the signal fires.
 */
export async function fetchMeshBytes(
  url: string,
  signal?: AbortSignal,
  onProgress?: DownloadProgress,
): Promise<ArrayBuffer> {
  let response: Response;
  try {
    response = await fetch(url, signal ? { signal } : undefined);
  } catch (error) {
    if (signal?.aborted) throw abortedError(url, error);
    throw new MeshError(
      'MESH_FETCH',
      `Could not download the mesh from "${url}": ${messageOf(error)}. Check the URL and that the server allows this page to read it (CORS).`,
      { cause: error },
    );
  }
  if (!response.ok) {
    const status = `${response.status}${response.statusText ? ` ${response.statusText}` : ''}`;
    throw new MeshError('MESH_FETCH', `Could not download the mesh from "${url}": the server answered HTTP ${status}.`);
  }
  const encoding = response.headers.get('content-encoding');
  const lengthHeader = response.headers.get('content-length');
  // With a compressed transfer the header counts compressed bytes while the stream yields decompressed ones.
  const total =
    lengthHeader !== null && (!encoding || encoding === 'identity') && /^\d+$/.test(lengthHeader)
      ? Number(lengthHeader)
      : undefined;
  const report = (loaded: number): void => {
    if (onProgress)
      onProgress(total === undefined ? { phase: 'download', loaded } : { phase: 'download', loaded, total });
  };
  try {
    if (!response.body) {
      const buffer = await response.arrayBuffer();
      report(buffer.byteLength);
      return buffer;
    }
    const reader = response.body.getReader();
    const chunks: Uint8Array[] = [];
    let loaded = 0;
    report(0);
    for (;;) {
      if (signal?.aborted) {
        await reader.cancel().catch(() => undefined);
        throw abortedError(url, signal.reason);
      }
      const { done, value } = await reader.read();
      if (done) break;
      chunks.push(value);
      loaded += value.byteLength;
      report(loaded);
    }
    const bytes = new Uint8Array(loaded);
    let offset = 0;
    for (const chunk of chunks) {
      bytes.set(chunk, offset);
      offset += chunk.byteLength;
    }
    return bytes.buffer;
  } catch (error) {
    if (error instanceof MeshError) throw error;
    if (signal?.aborted) throw abortedError(url, error);
    throw new MeshError('MESH_FETCH', `The download of "${url}" broke off: ${messageOf(error)}.`, { cause: error });
  }
}

function abortedError(url: string, cause: unknown): MeshError {
  return new MeshError('MESH_ABORTED', `Loading "${url}" was aborted.`, { cause });
}

function messageOf(error: unknown): string {
  if (error instanceof Error) {
    const cause = error.cause instanceof Error ? ` (${error.cause.message})` : '';
    return `${error.message}${cause}`;
  }
  return String(error);
}
