// A zip writer and reader for hand-ins (PKWARE APPNOTE 6.3: local headers, central directory, end record), methods 0
// (stored) and 8 (deflate) only, no zip64, no encryption. The reader trusts the central directory, never the local
// headers' sizes, so zips whose sizes follow the data (data descriptors: macOS Finder, Windows, `zip -` to a pipe) read.
import { crc32 } from './crc32';
import { InflateLimitError, deflateBytes, inflateBytes } from './deflateBytes';
import { ZipError } from './ZipError';

/** One file of a zip: its path inside the zip (`/`-separated) and its bytes. */
export interface ZipEntry {
  name: string;
  bytes: Uint8Array;
}

/** What `readZip` accepts before it refuses a zip. */
export interface ZipLimits {
  /** Entries (files and folders) at most, default: 200. */
  maxFiles: number;
  /** Unpacked bytes of one file at most, default: 1 MiB. */
  maxFileBytes: number;
  /** Unpacked bytes of all files together at most, default: 8 MiB. */
  maxTotalBytes: number;
}

/** The limits `readZip` uses when given none. */
export const DEFAULT_ZIP_LIMITS: Readonly<ZipLimits> = { maxFiles: 200, maxFileBytes: 1 << 20, maxTotalBytes: 8 << 20 };

const LOCAL = 0x04034b50;
const CENTRAL = 0x02014b50;
const END = 0x06054b50;
const ZIP64_LOCATOR = 0x07064b50;
/** General purpose flags: bit 0 encrypted, bit 6 strong encryption, bit 11 names in UTF-8. */
const ENCRYPTED = 0x0001 | 0x0040;
const UTF8_NAMES = 0x0800;
const METHOD_NAMES: Record<number, string> = {
  9: 'deflate64',
  12: 'bzip2',
  14: 'LZMA',
  93: 'Zstandard',
  95: 'XZ',
  98: 'PPMd',
  99: 'AES encryption',
};

/** Why a path may not be a zip entry's name, or null: empty, absolute, a drive, or a `..` part. */
export function unsafeZipName(name: string): string | null {
  const path = name.replace(/\\/g, '/');
  if (path === '' || path === '/') return 'an empty name';
  if (path.startsWith('/') || /^[A-Za-z]:/.test(path)) return 'an absolute path';
  if (path.split('/').includes('..')) return 'a path that climbs out of its folder with ".."';
  return null;
}

/** MS-DOS time and date of `date` (local time, 2-second steps; dates before 1980 are written as 1980-01-01). */
function dosDateTime(date: Date): { time: number; day: number } {
  if (date.getFullYear() < 1980) return { time: 0, day: (1 << 5) | 1 };
  return {
    time: (date.getHours() << 11) | (date.getMinutes() << 5) | (date.getSeconds() >> 1),
    day: ((date.getFullYear() - 1980) << 9) | ((date.getMonth() + 1) << 5) | date.getDate(),
  };
}

/**
 * A zip of `files`, each deflated unless that makes it larger (then stored), with its CRC-32, UTF-8 names and the time
 * `date` (default: now). Throws a ZipError for a name that is empty, absolute or climbs with `..`, or twice the same.
 */
export async function writeZip(files: readonly ZipEntry[], date: Date = new Date()): Promise<Uint8Array> {
  if (files.length > 0xffff)
    throw new ZipError(`a zip holds at most 65535 files without zip64, not ${files.length}; hand in fewer files`);
  const { time, day } = dosDateTime(date);
  const encoder = new TextEncoder();
  const seen = new Set<string>();
  const locals: Uint8Array[] = [];
  const centrals: Uint8Array[] = [];
  let offset = 0;
  for (const file of files) {
    const problem = unsafeZipName(file.name);
    if (problem)
      throw new ZipError(
        `"${file.name}" cannot go into a zip: it is ${problem}; give each file a name inside its folder`,
      );
    if (seen.has(file.name))
      throw new ZipError(`two files are named "${file.name}"; give each file of a zip its own name`);
    seen.add(file.name);
    const name = encoder.encode(file.name);
    const deflated = await deflateBytes(file.bytes, 'deflate-raw');
    const method = deflated.byteLength < file.bytes.byteLength ? 8 : 0;
    const data = method === 8 ? deflated : file.bytes;
    const crc = crc32(file.bytes);
    const local = new Uint8Array(30 + name.byteLength + data.byteLength);
    const l = new DataView(local.buffer);
    l.setUint32(0, LOCAL, true);
    l.setUint16(4, 20, true); // version needed: 2.0 (deflate)
    l.setUint16(6, UTF8_NAMES, true);
    l.setUint16(8, method, true);
    l.setUint16(10, time, true);
    l.setUint16(12, day, true);
    l.setUint32(14, crc, true);
    l.setUint32(18, data.byteLength, true);
    l.setUint32(22, file.bytes.byteLength, true);
    l.setUint16(26, name.byteLength, true);
    local.set(name, 30);
    local.set(data, 30 + name.byteLength);
    const central = new Uint8Array(46 + name.byteLength);
    const c = new DataView(central.buffer);
    c.setUint32(0, CENTRAL, true);
    c.setUint16(4, 0x0314, true); // made by: Unix, 2.0 (so the external attributes below are Unix modes)
    central.set(local.subarray(4, 30), 6); // version needed … extra length: the local header's fields, in the same order
    c.setUint32(38, (0o100644 << 16) >>> 0, true); // a regular file, rw-r--r--
    c.setUint32(42, offset, true);
    central.set(name, 46);
    locals.push(local);
    centrals.push(central);
    offset += local.byteLength;
    if (offset > 0xffffffff)
      throw new ZipError(
        'the files come to more than 4 GiB, more than a zip without zip64 holds; hand in fewer or smaller files',
      );
  }
  const centralSize = centrals.reduce((sum, part) => sum + part.byteLength, 0);
  const end = new Uint8Array(22);
  const e = new DataView(end.buffer);
  e.setUint32(0, END, true);
  e.setUint16(8, files.length, true);
  e.setUint16(10, files.length, true);
  e.setUint32(12, centralSize, true);
  e.setUint32(16, offset, true);
  return concat([...locals, ...centrals, end]);
}

function concat(parts: readonly Uint8Array[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((sum, part) => sum + part.byteLength, 0));
  let at = 0;
  for (const part of parts) {
    out.set(part, at);
    at += part.byteLength;
  }
  return out;
}

/** The offset of the end record: its signature, searched back from the end over the longest comment (65535 bytes). */
function findEnd(view: DataView): number {
  for (let at = view.byteLength - 22; at >= Math.max(0, view.byteLength - 22 - 0xffff); at--) {
    if (view.getUint32(at, true) === END && at + 22 + view.getUint16(at + 20, true) <= view.byteLength) return at;
  }
  return -1;
}

/**
 * The files of a zip (folders left out), read from its central directory: stored or deflated, each checked against
 * its CRC-32 and size. Throws a ZipError with one sentence for what is not a zip or is damaged, encrypted, zip64,
 * split, of another method, over `limits` (DEFAULT_ZIP_LIMITS), or holds a name that is absolute or climbs with `..`.
 */
export async function readZip(bytes: Uint8Array, limits: Partial<ZipLimits> = {}): Promise<ZipEntry[]> {
  const { maxFiles, maxFileBytes, maxTotalBytes } = { ...DEFAULT_ZIP_LIMITS, ...limits };
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const damaged = (what: string) =>
    new ZipError(`this zip is damaged (${what}); make the zip again and hand in the new one`);
  const end = bytes.byteLength >= 22 ? findEnd(view) : -1;
  if (end < 0) {
    const startsLikeZip = bytes.byteLength >= 4 && view.getUint32(0, true) === LOCAL;
    throw startsLikeZip
      ? damaged('its end is missing: it was cut short')
      : new ZipError('this file is not a zip; hand in a .zip file, or pick the folder itself');
  }
  const count = view.getUint16(end + 10, true);
  const centralSize = view.getUint32(end + 12, true);
  const centralStart = view.getUint32(end + 16, true);
  if (
    (end >= 20 && view.getUint32(end - 20, true) === ZIP64_LOCATOR) ||
    count === 0xffff ||
    centralStart === 0xffffffff ||
    centralSize === 0xffffffff
  ) {
    throw new ZipError(
      'this zip is a zip64 archive, which the lab does not read; make an ordinary zip of the few shader files',
    );
  }
  if (
    view.getUint16(end + 4, true) !== 0 ||
    view.getUint16(end + 6, true) !== 0 ||
    view.getUint16(end + 8, true) !== count
  ) {
    throw new ZipError('this zip is split over several files; make one zip of the shader files');
  }
  if (count > maxFiles)
    throw new ZipError(
      `this zip holds ${count} entries, more than the ${maxFiles} a hand-in may have; zip only the shader files`,
    );
  if (centralStart + centralSize > end) throw damaged('its table of contents lies outside it');
  const entries: ZipEntry[] = [];
  const names = new Set<string>();
  const decoder = new TextDecoder();
  let total = 0;
  let at = centralStart;
  for (let i = 0; i < count; i++) {
    if (at + 46 > end || view.getUint32(at, true) !== CENTRAL) throw damaged('its table of contents is broken');
    const flags = view.getUint16(at + 8, true);
    const method = view.getUint16(at + 10, true);
    const crc = view.getUint32(at + 16, true);
    const packed = view.getUint32(at + 20, true);
    const size = view.getUint32(at + 24, true);
    const nameLength = view.getUint16(at + 28, true);
    const next = at + 46 + nameLength + view.getUint16(at + 30, true) + view.getUint16(at + 32, true);
    const localAt = view.getUint32(at + 42, true);
    if (next > end) throw damaged('its table of contents is broken');
    // Names without the UTF-8 flag are CP437 by the standard, but tools write UTF-8 there too; both agree on ASCII.
    const name = decoder.decode(bytes.subarray(at + 46, at + 46 + nameLength)).replace(/\\/g, '/');
    at = next;
    if (flags & ENCRYPTED || method === 99)
      throw new ZipError(`"${name}" in this zip is encrypted; make the zip again without a password`);
    if (packed === 0xffffffff || size === 0xffffffff || localAt === 0xffffffff) {
      throw new ZipError(
        'this zip is a zip64 archive, which the lab does not read; make an ordinary zip of the few shader files',
      );
    }
    const problem = unsafeZipName(name);
    if (problem)
      throw new ZipError(`this zip holds "${name}", ${problem}; zip the folder's files with names inside it`);
    if (names.has(name))
      throw new ZipError(`this zip holds two files named "${name}"; make the zip again with each file once`);
    names.add(name);
    if (name.endsWith('/')) continue;
    if (method !== 0 && method !== 8) {
      throw new ZipError(
        `"${name}" in this zip is packed with ${METHOD_NAMES[method] ?? `method ${method}`}, which the lab does not read; make an ordinary (deflate) zip`,
      );
    }
    if (size > maxFileBytes)
      throw new ZipError(
        `"${name}" in this zip has ${size} bytes, more than the ${maxFileBytes} one file may have; leave it out of the zip`,
      );
    total += size;
    if (total > maxTotalBytes)
      throw new ZipError(`the files of this zip come to more than ${maxTotalBytes} bytes; zip only the shader files`);
    if (localAt + 30 > centralStart || view.getUint32(localAt, true) !== LOCAL)
      throw damaged(`"${name}" is not where its table of contents says`);
    const dataAt = localAt + 30 + view.getUint16(localAt + 26, true) + view.getUint16(localAt + 28, true);
    if (dataAt + packed > centralStart) throw damaged(`"${name}" runs past the end of its data`);
    const data = bytes.subarray(dataAt, dataAt + packed);
    let content: Uint8Array;
    try {
      content = method === 0 ? data : await inflateBytes(data, 'deflate-raw', size);
    } catch (error) {
      throw damaged(
        error instanceof InflateLimitError
          ? `"${name}" holds more than the ${size} bytes it says`
          : `"${name}" cannot be unpacked`,
      );
    }
    if (content.byteLength !== size || crc32(content) !== crc) throw damaged(`"${name}" does not match its checksum`);
    entries.push({ name, bytes: method === 0 ? content.slice() : content });
  }
  return entries;
}
