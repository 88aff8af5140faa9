import { MeshError } from '../MeshError';

// Text and JSON reading shared by the main thread and the course-JSON worker; three-free on purpose.

/** UTF-8 text of a file, or MESH_PARSE when it is not text. */
export function decodeText(view: Uint8Array, kind: string, where: string): string {
  // Not fatal: comments in old files are often Latin-1. Control characters, though, mean binary data.
  const text = new TextDecoder('utf-8').decode(view);
  // eslint-disable-next-line no-control-regex -- control characters are what tells a binary file from text
  if (/[\u0000-\u0008\u000e-\u001a]/.test(text)) {
    throw new MeshError(
      'MESH_PARSE',
      `The ${kind} file${where} contains binary data, not text; is it really a .${kind.toLowerCase()} file?`,
    );
  }
  return text;
}

/** The parsed JSON of a file, or MESH_PARSE with the parser's message. */
export function parseJson(view: Uint8Array, where: string): unknown {
  let text: string;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(view);
  } catch (error) {
    throw new MeshError('MESH_PARSE', `The JSON file${where} is not valid UTF-8 text.`, { cause: error });
  }
  try {
    return JSON.parse(text) as unknown;
  } catch (error) {
    throw new MeshError(
      'MESH_PARSE',
      `The JSON file${where} is not valid JSON: ${error instanceof Error ? error.message : String(error)}.`,
      { cause: error },
    );
  }
}

/** Which JSON mesh format an object is, from its keys (own keys only). */
export function jsonKind(json: unknown): 'course-json' | 'three-json' | 'gltf' | undefined {
  if (typeof json !== 'object' || json === null || Array.isArray(json)) return undefined;
  const has = (key: string): boolean => Object.prototype.hasOwnProperty.call(json, key);
  const record = json as Record<string, unknown>;
  if (has('vertexPositions')) return 'course-json';
  if (
    (has('type') && typeof record.type === 'string' && record.type.endsWith('Geometry')) ||
    (has('data') &&
      typeof record.data === 'object' &&
      record.data !== null &&
      Object.prototype.hasOwnProperty.call(record.data, 'attributes'))
  ) {
    return 'three-json';
  }
  if (has('asset')) return 'gltf';
  return undefined;
}
