// The course-JSON worker: decodes, parses and validates a large course-JSON file off the main thread, so the page
// stays responsive, and hands the typed arrays back without copying them. It never builds three objects.
import { MeshError } from '../../MeshError';
import { readCourseMesh } from './parseCourseMesh';
import { readCourseJsonBytes } from './readCourseJsonBytes';
import { jsonKind, parseJson } from '../readJson';
import type { CourseJsonReply, CourseJsonRequest } from './courseJsonMessages';

const scope = self as unknown as {
  onmessage: ((event: MessageEvent<CourseJsonRequest | { kind: 'ping' }>) => void) | null;
  postMessage(message: CourseJsonReply | { kind: 'pong' }, transfer?: Transferable[]): void;
};

scope.onmessage = ({ data: request }) => {
  // The main thread checks the worker runs (a CSP can forbid it) before it moves the file's bytes here.
  if ('kind' in request) {
    scope.postMessage({ kind: 'pong' });
    return;
  }
  try {
    const options = { maxTriangles: request.maxTriangles };
    // A plain course file is read straight from its bytes; anything else (or anything wrong) by the general path,
    // whose messages say what is wrong.
    let raw = readCourseJsonBytes(new Uint8Array(request.bytes), options);
    if (!raw) {
      const json = parseJson(new Uint8Array(request.bytes), request.where);
      if (request.format !== 'course-json' && jsonKind(json) !== 'course-json') {
        // Another JSON format: the main thread reads it, from the bytes it gets back.
        scope.postMessage({ kind: 'other', bytes: request.bytes }, [request.bytes]);
        return;
      }
      raw = readCourseMesh(json, options);
    }
    const transfer: Transferable[] = [raw.positions.buffer];
    if (raw.normals) transfer.push(raw.normals.buffer);
    if (raw.uvs) transfer.push(raw.uvs.buffer);
    if (raw.colors) transfer.push(raw.colors.buffer);
    if (ArrayBuffer.isView(raw.index)) transfer.push(raw.index.buffer);
    scope.postMessage({ kind: 'mesh', raw }, transfer);
  } catch (error) {
    const code = error instanceof MeshError ? error.code : 'MESH_PARSE';
    const message = error instanceof Error ? error.message : String(error);
    scope.postMessage({ kind: 'error', code, message });
  }
};
