import type { MeshFormat } from './MeshFormat';
import type { MeshFormatEntry } from './MeshFormatEntry';
import type { SniffedContent } from './SniffedContent';
import { JSON_STEP } from './jsonStep';
import { latin1 } from './latin1';
import { MESH_FORMATS } from './meshFormats';

/**
 * Recognises a mesh file by its content, with the registry's tests in their order: 'glTF' magic, a binary STL's exact
 * size, "ply", a JSON object ('json': the keys decide later), "solid", OBJ "v " lines. Undefined when nothing matches.
 */
export function sniffFormat(bytes: Uint8Array): MeshFormat | 'json' | undefined {
  const content = sniffedContent(bytes);
  return SNIFFS.find(({ test }) => test(content))?.format;
}

const formats: readonly MeshFormatEntry<MeshFormat>[] = MESH_FORMATS;
const SNIFFS: readonly { order: number; test: (content: SniffedContent) => boolean; format: MeshFormat | 'json' }[] = [
  ...formats.flatMap((entry) => entry.sniffs.map((sniff) => ({ ...sniff, format: entry.name }))),
  { ...JSON_STEP.sniff, format: 'json' as const },
].sort((a, b) => a.order - b.order);

function sniffedContent(bytes: Uint8Array): SniffedContent {
  // The first characters after a UTF-8 byte order mark and white space decide among the text formats.
  let start = bytes[0] === 0xef && bytes[1] === 0xbb && bytes[2] === 0xbf ? 3 : 0;
  while (start < bytes.length && isSpace(bytes[start] as number)) start++;
  let text: string | undefined;
  return {
    bytes,
    head: latin1(bytes, start, Math.min(bytes.length, start + 64)),
    text: () => (text ??= latin1(bytes, 0, Math.min(bytes.length, 65536))),
  };
}

/** White space as String.prototype.trimStart sees it in Latin-1: tab to carriage return, space, no-break space. */
function isSpace(byte: number): boolean {
  return (byte >= 0x09 && byte <= 0x0d) || byte === 0x20 || byte === 0xa0;
}
