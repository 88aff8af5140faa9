// The course-JSON fast path: reads a plain course mesh's bytes straight into typed arrays in one pass, without
// TextDecoder, JSON.parse or an array of boxed numbers. Measured in Node 20 on the 56 MB 1M-triangle sphere: decode +
// JSON.parse + readCourseMesh ≈ 900 ms (JSON.parse alone ≈ 600 ms), this ≈ 130 ms. What it does not fully understand,
// or what the general path would reject, it declines (undefined); the caller then runs the general path for the message.
import type { RawMesh } from '../../build/buildGeometry';
import { checkTriangleCount } from '../../build/checkTriangleCount';
import { colorsInUnitRange } from '../../build/colorsInUnitRange';
import { COURSE_KEYS } from './courseKeys';
import { latin1 } from '../latin1';

/** Exact doubles 1e0…1e22: a significand below 2^53 times or over one of them is one correctly rounded operation. */
const POWERS_OF_TEN = new Float64Array([
  1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20,
  1e21, 1e22,
]);
const TWO_TO_53 = 2 ** 53;
/** 2^128 − 2^103, half-way between the largest float32 and 2^128: from here on a double rounds to an infinite float32. */
const FLOAT32_OVERFLOW = 2 ** 128 - 2 ** 103;
/** Past any index: positions are counted in bytes, so no file can have this many vertices. */
const INDEX_LIMIT = 2 ** 32;

const QUOTE = 0x22;
const COMMA = 0x2c;
const MINUS = 0x2d;
const DOT = 0x2e;
const ZERO = 0x30;
const NINE = 0x39;
const COLON = 0x3a;
const OPEN_BRACKET = 0x5b;
const BACKSLASH = 0x5c;
const CLOSE_BRACKET = 0x5d;
const OPEN_BRACE = 0x7b;
const CLOSE_BRACE = 0x7d;

const POSITIONS = 0;
const INDICES = 3;
const COLORS = 4;
/** Every key readCourseMesh reads, with the field it fills (0 positions, 1 normals, 2 uvs, 3 indices, 4 colours). */
const KEY_BYTES = [
  COURSE_KEYS.positions,
  COURSE_KEYS.normals,
  COURSE_KEYS.uvs,
  COURSE_KEYS.indices,
  COURSE_KEYS.colors,
].flatMap((keys, field) => keys.map((key) => ({ field, bytes: Uint8Array.from(key, (c) => c.charCodeAt(0)) })));
/** A known key's value was null: the same as no key for the optional fields. */
const NULL = 'null';

/** Where the last readNumber call stopped (the byte after the number); one module slot instead of a result object. */
let numberEnd = 0;
/** Where the last nextItem call found the array's ']'. */
let listEnd = 0;
/** nextItem's answer at the closing ']'. */
const LIST_END = -1;

/** One array being read: its buffer grows by doubling and is cut to `length` at the end. */
interface Growing<T extends Float32Array | Uint32Array> {
  data: T;
  length: number;
  /** The largest entry (indices only), checked against the vertex count once the positions are known. */
  max: number;
}

/**
 * The course mesh of a JSON file's bytes, identical to the general path's (decode, JSON.parse, readCourseMesh), or
 * undefined when the file is anything else: non-ASCII bytes, escaped keys, nested unknown values, a number JSON or
 * float32 does not allow, a bad length or index, too many triangles. Never throws; three-free, so a worker can run it.
 */
export function readCourseJsonBytes(bytes: Uint8Array, options: { maxTriangles?: number } = {}): RawMesh | undefined {
  const n = bytes.length;
  const found: (Growing<Float32Array> | Growing<Uint32Array> | typeof NULL | undefined)[] = [
    undefined,
    undefined,
    undefined,
    undefined,
    undefined,
  ];
  let i = skipSpace(bytes, 0);
  if (bytes[i] !== OPEN_BRACE) return undefined;
  i = skipSpace(bytes, i + 1);
  if (bytes[i] === CLOSE_BRACE) return undefined; // {} has no vertexPositions
  for (;;) {
    if (bytes[i] !== QUOTE) return undefined;
    const keyStart = i + 1;
    i = keyStart;
    // Keys with escapes are left to JSON.parse: "vertex\u0050ositions" must not slip past as an unknown key.
    for (let c = bytes[i] as number; c !== QUOTE; c = bytes[++i] as number) {
      if (i >= n || c === BACKSLASH || c < 0x20 || c >= 0x80) return undefined;
    }
    const field = knownKey(bytes, keyStart, i);
    i = skipSpace(bytes, i + 1);
    if (bytes[i] !== COLON) return undefined;
    i = skipSpace(bytes, i + 1);
    const c = bytes[i];
    if (field >= 0) {
      // A duplicate (JSON.parse keeps the last) or a second name for the same array (an error there): give up.
      if (found[field] !== undefined) return undefined;
      if (c === OPEN_BRACKET) {
        if (field === INDICES) {
          const list: Growing<Uint32Array> = { data: new Uint32Array(startCapacity(n - i)), length: 0, max: 0 };
          i = readIndices(bytes, i + 1, list);
          if (i < 0) return undefined;
          found[field] = list;
        } else {
          const list: Growing<Float32Array> = { data: new Float32Array(startCapacity(n - i)), length: 0, max: 0 };
          i = readFloats(bytes, i + 1, list);
          if (i < 0) return undefined;
          found[field] = list;
        }
      } else if (c === 0x6e && field !== POSITIONS && isWord(bytes, i, 'null')) {
        found[field] = NULL;
        i += 4;
      } else {
        return undefined;
      }
    } else {
      i = skipValue(bytes, i);
      if (i < 0) return undefined;
    }
    i = skipSpace(bytes, i);
    if (bytes[i] === COMMA) {
      i = skipSpace(bytes, i + 1);
    } else if (bytes[i] === CLOSE_BRACE) {
      break;
    } else {
      return undefined;
    }
  }
  if (skipSpace(bytes, i + 1) !== n) return undefined;

  // readCourseMesh's checks, in its order; each failure there is a decline here (empty arrays were declined above).
  const positions = found[POSITIONS] as Growing<Float32Array> | undefined;
  if (positions === undefined) return undefined;
  const normals = found[1] === NULL ? undefined : (found[1] as Growing<Float32Array> | undefined);
  const uvs = found[2] === NULL ? undefined : (found[2] as Growing<Float32Array> | undefined);
  const indices = found[INDICES] === NULL ? undefined : (found[INDICES] as Growing<Uint32Array> | undefined);
  const colors = found[COLORS] === NULL ? undefined : (found[COLORS] as Growing<Float32Array> | undefined);
  if (positions.length % 3 !== 0) return undefined;
  const vertexCount = positions.length / 3;
  if (normals && normals.length !== positions.length) return undefined;
  if (uvs && uvs.length !== vertexCount * 2) return undefined;
  if (colors && colors.length !== vertexCount * 3 && colors.length !== vertexCount * 4) return undefined;
  if (indices && indices.length % 3 !== 0) return undefined;
  if (!indices && vertexCount % 3 !== 0) return undefined;
  try {
    checkTriangleCount(indices ? indices.length / 3 : vertexCount / 3, options.maxTriangles, 'The course mesh');
  } catch {
    return undefined;
  }
  if (indices && indices.max >= vertexCount) return undefined;
  let rgb: Float32Array | null = null;
  if (colors) {
    try {
      rgb = colorsInUnitRange(
        colors.data.slice(0, colors.length),
        colors.length === vertexCount * 3 ? 3 : 4,
        'The course mesh',
        String,
      );
    } catch {
      return undefined;
    }
  }

  let index: Uint16Array | Uint32Array | null = null;
  if (indices) {
    const used = indices.data.subarray(0, indices.length);
    index = vertexCount <= 65535 ? new Uint16Array(used) : used.slice();
  }
  return {
    positions: positions.data.slice(0, positions.length),
    normals: normals ? normals.data.slice(0, normals.length) : null,
    uvs: uvs ? uvs.data.slice(0, uvs.length) : null,
    colors: rgb,
    index,
    label: 'The course mesh',
    checked: true,
  };
}

/** A first buffer size for an array that starts with `remaining` bytes left in the file (numbers take 6–10 bytes). */
function startCapacity(remaining: number): number {
  return Math.max(64, remaining >>> 4);
}

/** The floats of an array whose '[' is just before `i`, into `list`; the byte after its ']', or -1 to decline. */
function readFloats(bytes: Uint8Array, i: number, list: Growing<Float32Array>): number {
  let data = list.data;
  let count = 0;
  i = skipSpace(bytes, i);
  if (bytes[i] === CLOSE_BRACKET) return -1; // an empty array is always an error of the general path
  for (;;) {
    const value = readNumber(bytes, i);
    // NaN: not a JSON number. Past FLOAT32_OVERFLOW the general path's float32 is infinite, which it rejects.
    if (!(value < FLOAT32_OVERFLOW && value > -FLOAT32_OVERFLOW)) return -1;
    if (count === data.length) data = doubled(data, new Float32Array(data.length * 2));
    data[count++] = value;
    i = numberEnd;
    const next = nextItem(bytes, i);
    if (next === LIST_END) break;
    if (next < 0) return -1;
    i = next;
  }
  list.data = data;
  list.length = count;
  return listEnd + 1;
}

/**
 * The indices of an array whose '[' is just before `i`, into `list`: whole numbers from 0 (JSON.parse reads "-0",
 * "2.0" and "2e0" as such too); the byte after its ']', or -1. The vertex count is checked later: the positions may
 * come after.
 */
function readIndices(bytes: Uint8Array, i: number, list: Growing<Uint32Array>): number {
  let data = list.data;
  let count = 0;
  let max = 0;
  i = skipSpace(bytes, i);
  if (bytes[i] === CLOSE_BRACKET) return -1;
  for (;;) {
    let c = bytes[i] as number;
    let k = 0;
    if (c > ZERO && c <= NINE) {
      // The common case, digits only, read here; anything else goes through readNumber from the start.
      let j = i;
      do {
        k = k * 10 + (c - ZERO);
        c = bytes[++j] as number;
      } while (c >= ZERO && c <= NINE);
      if (c === DOT || c === 0x65 || c === 0x45 || k >= INDEX_LIMIT) {
        k = readNumber(bytes, i);
        j = numberEnd;
      }
      i = j;
    } else {
      k = readNumber(bytes, i);
      i = numberEnd;
    }
    // NaN fails every comparison.
    if (!(k >= 0 && k < INDEX_LIMIT && Math.floor(k) === k)) return -1;
    if (k > max) max = k;
    if (count === data.length) data = doubled(data, new Uint32Array(data.length * 2));
    data[count++] = k;
    const next = nextItem(bytes, i);
    if (next === LIST_END) break;
    if (next < 0) return -1;
    i = next;
  }
  list.data = data;
  list.length = count;
  list.max = max;
  return listEnd + 1;
}

/** `bigger` with `data` copied to its start: a full buffer grown by doubling. */
function doubled<T extends Float32Array | Uint32Array>(data: T, bigger: T): T {
  bigger.set(data);
  return bigger;
}

/**
 * After an array item that ends before `i`: the start of the next item (after the comma and white space), LIST_END at
 * the closing ']' (its position in listEnd), or -2 for anything else.
 */
function nextItem(bytes: Uint8Array, i: number): number {
  let c = bytes[i] as number;
  while (c === 0x20 || c === 0x0a || c === 0x0d || c === 0x09) c = bytes[++i] as number;
  if (c === CLOSE_BRACKET) {
    listEnd = i;
    return LIST_END;
  }
  if (c !== COMMA) return -2;
  c = bytes[++i] as number;
  while (c === 0x20 || c === 0x0a || c === 0x0d || c === 0x09) c = bytes[++i] as number;
  return i;
}

/**
 * The double of the JSON number at `i` (grammar -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?), equal to Number()
 * of its text, or NaN when the bytes there are not one; sets numberEnd. A leading zero followed by digits ("01") ends
 * the number after the 0, and the caller declines on the digit that follows.
 */
function readNumber(bytes: Uint8Array, i: number): number {
  let c = bytes[i] as number;
  const negative = c === MINUS;
  if (negative) c = bytes[++i] as number;
  const start = i;
  // While the significand stays below 2^53 each step is exact, and once it reaches 2^53 it never drops below again.
  let significand = 0;
  let exponent = 0;
  if (c === ZERO) {
    c = bytes[++i] as number;
  } else if (c > ZERO && c <= NINE) {
    do {
      significand = significand * 10 + (c - ZERO);
      c = bytes[++i] as number;
    } while (c >= ZERO && c <= NINE);
  } else {
    return NaN;
  }
  if (c === DOT) {
    c = bytes[++i] as number;
    if (!(c >= ZERO && c <= NINE)) return NaN;
    do {
      significand = significand * 10 + (c - ZERO);
      exponent--;
      c = bytes[++i] as number;
    } while (c >= ZERO && c <= NINE);
  }
  if (c === 0x65 || c === 0x45) {
    c = bytes[++i] as number;
    const minus = c === MINUS;
    if (minus || c === 0x2b) c = bytes[++i] as number;
    if (!(c >= ZERO && c <= NINE)) return NaN;
    let e = 0;
    do {
      e = e * 10 + (c - ZERO);
      c = bytes[++i] as number;
    } while (c >= ZERO && c <= NINE);
    exponent += minus ? -e : e;
  }
  numberEnd = i;
  let value: number;
  if (significand < TWO_TO_53 && exponent >= -22 && exponent <= 22) {
    value =
      exponent >= 0
        ? significand * (POWERS_OF_TEN[exponent] as number)
        : significand / (POWERS_OF_TEN[-exponent] as number);
  } else {
    value = Number(latin1(bytes, start, i));
  }
  return negative ? -value : value;
}

/** The byte after an unknown key's value (string, number, true, false or null), or -1: objects and arrays decline. */
function skipValue(bytes: Uint8Array, i: number): number {
  const c = bytes[i] as number;
  if (c === QUOTE) return skipString(bytes, i + 1);
  if (c === MINUS || (c >= ZERO && c <= NINE)) {
    const value = readNumber(bytes, i);
    return value === value ? numberEnd : -1;
  }
  if (c === 0x74) return isWord(bytes, i, 'true') ? i + 4 : -1;
  if (c === 0x66) return isWord(bytes, i, 'false') ? i + 5 : -1;
  if (c === 0x6e) return isWord(bytes, i, 'null') ? i + 4 : -1;
  return -1;
}

/** The byte after the closing quote of a string that starts at `i` (after its opening quote), or -1 where JSON.parse would fail or the text is not ASCII. */
function skipString(bytes: Uint8Array, i: number): number {
  const n = bytes.length;
  for (; i < n; i++) {
    const c = bytes[i] as number;
    if (c === QUOTE) return i + 1;
    if (c < 0x20 || c >= 0x80) return -1;
    if (c === BACKSLASH) {
      const e = bytes[++i];
      if (e === 0x75) {
        for (let k = 0; k < 4; k++) {
          const h = bytes[++i];
          if (h === undefined || !((h >= ZERO && h <= NINE) || (h >= 0x41 && h <= 0x46) || (h >= 0x61 && h <= 0x66)))
            return -1;
        }
      } else if (!(
        e === QUOTE ||
        e === BACKSLASH ||
        e === 0x2f ||
        e === 0x62 ||
        e === 0x66 ||
        e === 0x6e ||
        e === 0x72 ||
        e === 0x74
      )) {
        return -1;
      }
    }
  }
  return -1;
}

/** The field of the key the bytes [start, end) spell (see KEY_BYTES), or -1. */
function knownKey(bytes: Uint8Array, start: number, end: number): number {
  for (const { field, bytes: key } of KEY_BYTES) {
    if (key.length !== end - start) continue;
    let j = 0;
    while (j < key.length && bytes[start + j] === key[j]) j++;
    if (j === key.length) return field;
  }
  return -1;
}

/** Whether the ASCII word is at `i`. */
function isWord(bytes: Uint8Array, i: number, word: string): boolean {
  for (let k = 0; k < word.length; k++) if (bytes[i + k] !== word.charCodeAt(k)) return false;
  return true;
}

/** The first byte from `i` that is not JSON whitespace (space, tab, line feed, carriage return). */
function skipSpace(bytes: Uint8Array, i: number): number {
  let c = bytes[i];
  while (c === 0x20 || c === 0x0a || c === 0x0d || c === 0x09) c = bytes[++i];
  return i;
}
