import type { RawMesh } from '../../build/buildGeometry';
import type { MeshErrorCode } from '../../MeshError';

/** What the main thread sends the course-JSON worker. */
export interface CourseJsonRequest {
  bytes: ArrayBuffer;
  /** `' (name)'` for messages, or `''`. */
  where: string;
  /** `'course-json'` when the caller already knows, else the worker checks the keys. */
  format?: 'course-json' | 'json';
  maxTriangles?: number;
}

/** What the worker answers: the arrays, an error to report, or "not course JSON" with the bytes back. */
export type CourseJsonReply =
  | { kind: 'mesh'; raw: RawMesh }
  | { kind: 'error'; code: MeshErrorCode; message: string }
  | { kind: 'other'; bytes: ArrayBuffer };
