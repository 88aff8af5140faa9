import type { MeshFormat } from './MeshFormat';
import { latin1 } from './latin1';

/**
 * Recognises a mesh file by its content: 'glTF' magic, a binary STL's exact size (84 + 50 × n bytes, checked before
 * the text tests because binary headers often start with "solid"), "ply", "solid", a JSON object ('json': the keys
 * decide later) or OBJ "v " lines. Undefined when nothing matches.
 */
export function sniffFormat(bytes: Uint8Array): MeshFormat | 'json' | undefined {
  if (bytes.length >= 12 && bytes[0] === 0x67 && bytes[1] === 0x6c && bytes[2] === 0x54 && bytes[3] === 0x46) return 'glb';
  if (bytes.length >= 84) {
    const count = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength).getUint32(80, true);
    if (84 + 50 * count === bytes.length) return 'stl';
  }
  // The first characters after a UTF-8 byte order mark and white space decide among PLY, JSON and ASCII STL.
  let start = bytes[0] === 0xef && bytes[1] === 0xbb && bytes[2] === 0xbf ? 3 : 0;
  while (start < bytes.length && isSpace(bytes[start] as number)) start++;
  const head = latin1(bytes, start, Math.min(bytes.length, start + 64));
  if (/^ply\s/.test(head)) return 'ply';
  if (head.startsWith('{')) return 'json';
  if (/^solid(\s|$)/.test(head)) return 'stl';
  const text = latin1(bytes, 0, Math.min(bytes.length, 65536));
  if (/^[ \t]*v[ \t]+[-+.\d]/m.test(text) && !/[\u0000-\u0008\u000e-\u001f]/.test(text)) return 'obj';
  return undefined;
}

/** White space as String.prototype.trimStart sees it in Latin-1: tab to carriage return, space, no-break space. */
function isSpace(byte: number): boolean {
  return (byte >= 0x09 && byte <= 0x0d) || byte === 0x20 || byte === 0xa0;
}

