import type { RawMesh } from '../../build/buildGeometry';
import { readCourseJsonBytes } from './readCourseJsonBytes';
import { readCourseJsonOffThread } from './readCourseJsonOffThread';

/**
 * A large file that is, or may be, course JSON (see OFF_THREAD_BYTES), read by the byte reader: in a worker when one
 * can run, else on this thread. Resolves to the arrays, or to the bytes when the file is other JSON, or course JSON
 * the byte reader leaves to the general path (whose messages say what is wrong). The bytes are moved to the worker:
 * the caller must use the ones returned. Rejects with the MeshError the file deserves.
 */
export async function readLargeCourseJson(
  bytes: ArrayBuffer,
  format: 'json' | 'course-json',
  where: string,
  signal: AbortSignal | undefined,
  maxTriangles: number | undefined,
): Promise<{ raw: RawMesh } | { bytes: ArrayBuffer }> {
  const limit = maxTriangles !== undefined ? { maxTriangles } : {};
  const result = await readCourseJsonOffThread({ bytes, where, format, ...limit }, signal);
  if ('raw' in result) return result;
  const raw = readCourseJsonBytes(new Uint8Array(result.bytes), limit);
  return raw ? { raw } : { bytes: result.bytes };
}
