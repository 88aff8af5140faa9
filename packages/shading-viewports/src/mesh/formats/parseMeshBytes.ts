import type * as THREE from 'three';
import { MeshError } from '../MeshError';
import { buildGeometry, type BuildGeometryOptions } from '../build/buildGeometry';
import { OFF_THREAD_BYTES } from './courseJson/readCourseJsonOffThread';
import { readLargeCourseJson } from './courseJson/readLargeCourseJson';
import { extensionList } from './extensionList';
import type { FileContext } from './FileContext';
import { formatEntry } from './formatEntry';
import { formatFromName } from './formatFromName';
import type { FormatInput } from './FormatInput';
import { JSON_STEP } from './jsonStep';
import type { MeshFormat } from './MeshFormat';
import type { MeshFormatEntry } from './MeshFormatEntry';
import { MESH_FORMATS } from './meshFormats';
import { jsonKind, parseJson } from './readJson';
import { sniffFormat } from './sniffFormat';

/** Where the bytes came from and what the caller said they are. */
export interface ParseMeshBytesContext extends FileContext {
  /** The `format` option: wins over the name and the content. */
  format?: MeshFormat;
}

/**
 * Parses the bytes of a mesh file into a geometry with its format's parser (meshFormats.ts). The format is the
 * `format` option, else the name's extension, else sniffed from the content; JSON is told apart by its keys. Throws
 * (or rejects with) MeshError.
 */
export async function parseMeshBytes(
  bytes: ArrayBuffer,
  context: ParseMeshBytesContext,
  options: BuildGeometryOptions,
): Promise<THREE.BufferGeometry> {
  const where = context.name ? ` "${context.name}"` : '';
  if (bytes.byteLength === 0) throw new MeshError('MESH_EMPTY', `The mesh file${where} is empty (0 bytes).`);
  const { format: given, ...fileContext } = context;
  const detected =
    given ?? (context.name ? formatFromName(context.name) : undefined) ?? sniffFormat(new Uint8Array(bytes));
  if (detected === undefined) {
    const formats: readonly MeshFormatEntry<MeshFormat>[] = MESH_FORMATS;
    const extensions = [...formats.flatMap((format) => format.extensions), ...JSON_STEP.extensions];
    throw new MeshError(
      'MESH_FORMAT',
      `The format of the mesh file${where} is not recognised; use a ${extensionList(extensions)} file, or pass the \`format\` option.`,
    );
  }
  let input = formatInput(bytes, where, fileContext);
  if ((detected === 'json' || detected === 'course-json') && bytes.byteLength >= OFF_THREAD_BYTES) {
    // A big course-JSON file is parsed and validated by the byte reader (in a worker when it can); the main thread
    // only wraps the arrays. Other JSON comes back as bytes, for the general path below.
    const read = await readLargeCourseJson(bytes, detected, where, context.signal, options.maxTriangles);
    if ('raw' in read) return buildGeometry(read.raw, options);
    input = formatInput(read.bytes, where, fileContext);
  }
  return formatEntry(detected === 'json' ? jsonFormat(input) : detected).parse(input, options);
}

/** The JSON format the keys of the file name: course JSON, three.js JSON or glTF; MESH_FORMAT for other JSON. */
function jsonFormat(input: FormatInput): MeshFormat {
  const kind = jsonKind(input.json());
  if (kind === undefined) {
    throw new MeshError(
      'MESH_FORMAT',
      `The JSON file${input.where} is not a mesh this loader knows: expected course JSON ("vertexPositions", …), three.js geometry JSON ("type": "BufferGeometry") or glTF ("asset").`,
    );
  }
  return kind;
}

function formatInput(bytes: ArrayBuffer, where: string, context: FileContext): FormatInput {
  let json: { value: unknown } | undefined;
  return {
    bytes,
    where,
    context,
    json: () => (json ??= { value: parseJson(new Uint8Array(bytes), where) }).value,
  };
}
