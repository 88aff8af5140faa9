// Proves the course-JSON byte reader returns bit-for-bit the general path's arrays (TextDecoder, JSON.parse, readCourseMesh) or declines, on the teapot, seeded random meshes, hand-listed bad inputs and seeded corruptions; does NOT measure its speed.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import type { RawMesh } from '../../../packages/shading-viewports/src/mesh/build/buildGeometry';
import { readCourseMesh } from '../../../packages/shading-viewports/src/mesh/formats/courseJson/parseCourseMesh';
import { readCourseJsonBytes } from '../../../packages/shading-viewports/src/mesh/formats/courseJson/readCourseJsonBytes';
import { COURSE_KEYS } from '../../../packages/shading-viewports/src/mesh/formats/courseJson/courseKeys';
import { seededRandom as prng } from '../../oracles/seededRandom';

type Options = { maxTriangles?: number };

const encode = (text: string): Uint8Array => new TextEncoder().encode(text);

/** The general path, or undefined where it throws. */
function general(bytes: Uint8Array, options?: Options): RawMesh | undefined {
  try {
    return readCourseMesh(JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(bytes)), options);
  } catch {
    return undefined;
  }
}

/** The bytes of a typed array (or null), so that -0, NaN payloads and the index type all count. */
function view(array: ArrayLike<number> | null | undefined): Uint8Array | null {
  if (array === null || array === undefined) return null;
  const typed = array as Float32Array;
  return new Uint8Array(typed.buffer, typed.byteOffset, typed.byteLength);
}

/** Where two byte arrays first differ, or 'none' (toEqual on big typed arrays is slow). */
function difference(a: Uint8Array | null, b: Uint8Array | null): string {
  if (a === null || b === null) return a === b ? 'none' : 'one is null';
  if (a.length !== b.length) return `lengths ${a.length} and ${b.length}`;
  for (let k = 0; k < a.length; k++) if (a[k] !== b[k]) return `byte ${k}`;
  return 'none';
}

function expectSame(fast: RawMesh | undefined, slow: RawMesh | undefined): void {
  expect(fast).toBeDefined();
  expect(slow).toBeDefined();
  if (!fast || !slow) return;
  expect(fast.label).toBe(slow.label);
  expect(fast.checked).toBe(true);
  for (const key of ['positions', 'normals', 'uvs', 'index'] as const) {
    const a = fast[key] ?? null;
    const b = slow[key] ?? null;
    expect(a === null ? null : a.constructor, key).toBe(b === null ? null : b.constructor);
    expect(difference(view(a), view(b)), key).toBe('none');
    // Cut to size: no doubled buffer is kept behind the array.
    if (a !== null) expect((a as Float32Array).buffer.byteLength, key).toBe((a as Float32Array).byteLength);
  }
}

/** Fast and general agree: the same mesh, or the fast path declines where the general path throws. Returns whether the fast path read it. */
function expectAgree(bytes: Uint8Array, options?: Options): boolean {
  const slow = general(bytes, options);
  const fast = readCourseJsonBytes(bytes, options);
  if (slow === undefined) expect(fast).toBeUndefined();
  else if (fast !== undefined) expectSame(fast, slow);
  return fast !== undefined;
}

describe('readCourseJsonBytes', () => {
  it('reads the course teapot bit for bit as the general path does', () => {
    const path = fileURLToPath(
      new URL('../../../packages/shading-viewports/src/mesh/primitives/teapot.json', import.meta.url),
    );
    const bytes = new Uint8Array(readFileSync(path));
    const fast = readCourseJsonBytes(bytes);
    expectSame(fast, general(bytes));
    expect(fast?.positions.length).toBe(2376);
    expect(fast?.index).toBeInstanceOf(Uint16Array);
  });

  it('reads the teapot under every other name of its arrays bit for bit as the general path does, and as the teapot itself', () => {
    const path = fileURLToPath(
      new URL('../../../packages/shading-viewports/src/mesh/primitives/teapot.json', import.meta.url),
    );
    const text = readFileSync(path, 'utf8');
    const original = readCourseJsonBytes(encode(text));
    for (const uvs of COURSE_KEYS.uvs) {
      for (const indices of COURSE_KEYS.indices) {
        const renamed = encode(text.replace('"vertexTextureCoords"', `"${uvs}"`).replace('"indices"', `"${indices}"`));
        const fast = readCourseJsonBytes(renamed);
        expectSame(fast, general(renamed));
        expectSame(fast, original);
      }
    }
  });

  it('declines two names for one array and an unknown whole-number array without an index (the general path rejects both)', () => {
    const both = encode('{"vertexPositions":[0,0,0,1,0,0,0,1,0],"indices":[0,1,2],"vertexIndices":[0,1,2]}');
    const unknown = encode('{"vertexPositions":[0,0,0,1,0,0,0,1,0],"faces":[0,1,2]}');
    for (const bytes of [both, unknown]) {
      expect(general(bytes)).toBeUndefined();
      expect(readCourseJsonBytes(bytes)).toBeUndefined();
    }
  });

  it('reads seeded random meshes, numbers printed in many forms, as the general path does (or declines where it throws)', () => {
    const random = prng(20240601);
    const pick = <T>(list: readonly T[]): T => list[Math.floor(random() * list.length)] as T;
    const space = (): string => pick(['', '', '', ' ', '\n', '\t', '\r\n  ', '  ']);
    const digits = (count: number): string => Array.from({ length: count }, () => Math.floor(random() * 10)).join('');
    const float = (): string => {
      const x = (random() - 0.5) * 10 ** Math.floor(random() * 8 - 3);
      switch (Math.floor(random() * 16)) {
        case 0:
          return String(Math.round(x * 100));
        case 1:
          return pick(['-0', '-0.0', '0', '0.0', '0e5', '-0E-3', '0.000']);
        case 2:
          return pick(['1e-7', '1E+3', '-2.5e-310', '2.5e-310', '1e-45', '1.4e-45', '7e-46', '1e-39', '1e007', '1E-0']);
        case 3:
          return `${pick(['', '-'])}${1 + Math.floor(random() * 9)}${digits(19 + Math.floor(random() * 6))}`; // 20+ digits
        case 4:
          return `${pick(['', '-'])}${Math.floor(random() * 9)}.${digits(20 + Math.floor(random() * 10))}`;
        case 5:
          return `${pick(['', '-'])}${digits(1).replace(/^0/, '1')}.${digits(3)}e${pick(['', '+', '-'])}${Math.floor(random() * 40)}`;
        case 6:
          return random() < 0.9
            ? String(Math.round(x))
            : pick([
                '3.4028235e38',
                '-3.4028235e38',
                '3.4028234663852886e38',
                '3.40282356779733e38',
                '340282346638528859811704183484516925440',
                '3.4028236e38',
                '-3.4028236e38',
              ]);
        case 7:
          return x.toPrecision(17);
        case 8:
          return x.toExponential(Math.floor(random() * 12)).replace('e', pick(['e', 'E']));
        case 9:
          return `0.${'0'.repeat(Math.floor(random() * 30))}${digits(1 + Math.floor(random() * 8))}`;
        case 10:
          return `${digits(1).replace(/^0/, '7')}${'0'.repeat(Math.floor(random() * 25))}`;
        case 11:
          return String(Math.fround(x));
        default:
          return String(Math.round(x * 1e6) / 1e6);
      }
    };
    const index = (k: number): string =>
      pick([
        String(k),
        String(k),
        String(k),
        `${k}.0`,
        `${k}e0`,
        `${k}E0`,
        `${k * 10}e-1`,
        `${k * 10}E-1`,
        k === 0 ? '-0' : String(k),
        k === 0 ? '0e-400' : `${k}.000`,
      ]);
    const list = (items: string[]): string => `[${space()}${items.join(`${space()},${space()}`)}${space()}]`;
    const unknown = (): [string, string] =>
      pick<[string, string]>([
        ['name', '"a \\"quoted\\" \\\\ back\\/slash \\u00e9\\uD83D\\n\\t\\b\\f\\r"'],
        ['version', String(Math.floor(random() * 10))],
        ['scale', '-1.5e+2'],
        ['flag', pick(['true', 'false', 'null'])],
        ['', '""'],
        ['__proto__', '"x"'],
        ['vertexPositionsX', '"not a known key"'],
      ]);
    let read = 0;
    for (let round = 0; round < 200; round++) {
      const vertexCount = 3 * (1 + Math.floor(random() * 12));
      const floats = (count: number): string[] => Array.from({ length: count }, float);
      const entries: [string, string][] = [['vertexPositions', list(floats(vertexCount * 3))]];
      const optional = (key: string, count: number): void => {
        const r = random();
        if (r < 0.45) entries.push([key, list(floats(count))]);
        else if (r < 0.6) entries.push([key, 'null']);
      };
      // Any of the names real course files give each array (COURSE_KEYS), and now and then an unknown array of
      // whole numbers, which the general path rejects when no index is named (and the byte reader declines).
      optional(pick(COURSE_KEYS.normals), vertexCount * 3);
      optional(pick(COURSE_KEYS.uvs), vertexCount * 2);
      const r = random();
      const indexKey = pick(COURSE_KEYS.indices);
      if (r < 0.5)
        entries.push([
          indexKey,
          list(
            Array.from({ length: 3 * (1 + Math.floor(random() * 20)) }, () =>
              index(Math.floor(random() * vertexCount)),
            ),
          ),
        ]);
      else if (r < 0.6) entries.push([indexKey, 'null']);
      const withUnknownArray = random() < 0.1;
      if (withUnknownArray)
        entries.push([
          pick(['faces', 'triangles', 'elements']),
          list(Array.from({ length: 3 }, () => String(Math.floor(random() * vertexCount)))),
        ]);
      for (let k = Math.floor(random() * 3); k > 0; k--) entries.push(unknown());
      // Shuffle the key order (indices may come before the positions).
      for (let k = entries.length - 1; k > 0; k--) {
        const j = Math.floor(random() * (k + 1));
        [entries[k], entries[j]] = [entries[j] as [string, string], entries[k] as [string, string]];
      }
      // One unknown key of each name at most: JSON.parse keeps the last of duplicates, which changes nothing here, but keep it plain.
      const seen = new Set<string>();
      const body = entries
        .filter(([key]) => !seen.has(key) && seen.add(key))
        .map(([key, value]) => `${space()}"${key}"${space()}:${space()}${value}`);
      const text = `${space()}{${body.join(',')}${space()}}${space()}`;
      // Every form above is plain JSON the fast path knows: where the general path reads it, so must the fast path.
      const bytes = encode(text);
      const slow = general(bytes);
      if (withUnknownArray) {
        // An array under an unknown key sends the file to the general path: the byte reader reads it the same or declines.
        expectAgree(bytes);
      } else if (slow === undefined) {
        expect(readCourseJsonBytes(bytes)).toBeUndefined();
      } else {
        expectSame(readCourseJsonBytes(bytes), slow);
        read++;
      }
    }
    // The general path throws only on a float32 overflow (3.4028236e38, 5e39): both outcomes must occur.
    expect(read).toBeGreaterThan(100);
    expect(read).toBeLessThan(200);
  });

  it('rounds exactly like the general path at the float32 limits, and declines what overflows float32', () => {
    const one = (x: string): Uint8Array => encode(`{"vertexPositions":[${x},0,0,0,0,0,0,0,0]}`);
    const largest = 2 ** 128 - 2 ** 103; // rounds to an infinite float32 (tie to even)
    expect(Math.fround(largest)).toBe(Infinity);
    for (const x of [
      '3.4028235e38',
      '-3.4028235e38',
      '3.4028235677973362e38',
      '3.40282346638528859811704183484516925440e+38',
      '1e-45',
      '-2.5e-310',
      '0.1',
      '0.30000000000000004',
      '123456789012345678901234567890',
    ]) {
      expect(expectAgree(one(x)), x).toBe(true);
    }
    for (const x of ['3.4028236e38', '-3.4028236e38', '3.4028235677973366e38', '1e39', '1e400', '-1e400']) {
      expect(general(one(x)), x).toBeUndefined();
      expect(readCourseJsonBytes(one(x)), x).toBeUndefined();
    }
    expect(Object.is(readCourseJsonBytes(one('-0'))?.positions[0], -0)).toBe(true);
    expect(Object.is(readCourseJsonBytes(one('-0.0'))?.positions[0], -0)).toBe(true);
    expect(Object.is(readCourseJsonBytes(one('-2.5e-310'))?.positions[0], -0)).toBe(true);
  });

  it('gives a Uint32 index above 65535 vertices and a Uint16 one at 65535, like the general path', () => {
    for (const vertexCount of [65535, 65536]) {
      const positions = Array.from({ length: vertexCount * 3 }, (_, k) => (k % 7) * 0.5).join(',');
      const bytes = encode(`{"indices":[0,1,${vertexCount - 1}],"vertexPositions":[${positions}]}`);
      const fast = readCourseJsonBytes(bytes);
      expectSame(fast, general(bytes));
      expect(fast?.index).toBeInstanceOf(vertexCount <= 65535 ? Uint16Array : Uint32Array);
    }
  });

  it('honours maxTriangles (default 5 000 000) as the general path does', () => {
    const bytes = encode('{"vertexPositions":[0,0,0,1,0,0,0,1,0],"indices":[0,1,2,2,1,0]}');
    expect(readCourseJsonBytes(bytes, { maxTriangles: 1 })).toBeUndefined();
    expect(general(bytes, { maxTriangles: 1 })).toBeUndefined();
    expectSame(readCourseJsonBytes(bytes, { maxTriangles: 2 }), general(bytes, { maxTriangles: 2 }));
    const big = encode(`{"vertexPositions":[0,0,0,1,0,0,0,1,0],"indices":[${'0,1,2,'.repeat(5_000_000)}0,1,2]}`);
    expect(readCourseJsonBytes(big)).toBeUndefined(); // 5 000 001 triangles
  });

  const tri = '"vertexPositions":[0,0,0,1,0,0,0,1,0]';
  const declined: [string, string | Uint8Array][] = [
    ['a non-ASCII byte in a string', `{${tri},"name":"é"}`],
    ['a byte ≥ 0x80 outside strings', Uint8Array.from([...encode(`{${tri}}`), 0xa0])],
    ['a BOM', Uint8Array.from([0xef, 0xbb, 0xbf, ...encode(`{${tri}}`)])],
    ['an array at the top', '[0,0,0,1,0,0,0,1,0]'],
    ['a number at the top', '1'],
    ['null at the top', 'null'],
    ['an empty object', '{}'],
    ['an empty file', ''],
    ['only whitespace', ' \n'],
    ['no vertexPositions', '{"vertexNormals":[0,0,1,0,0,1,0,0,1]}'],
    ['vertexPositions null', '{"vertexPositions":null}'],
    ['a duplicate vertexPositions', `{${tri},${tri}}`],
    ['a duplicate null optional key', `{${tri},"indices":null,"indices":[0,1,2]}`],
    ['vertexPositions a string', '{"vertexPositions":"0,0,0"}'],
    ['vertexPositions an object', '{"vertexPositions":{"0":0}}'],
    ['vertexNormals true', `{${tri},"vertexNormals":true}`],
    ['a string in the positions', '{"vertexPositions":[0,0,0,1,0,0,0,1,"0"]}'],
    ['null in the positions', '{"vertexPositions":[0,0,0,1,0,0,0,1,null]}'],
    ['a nested array in the positions', '{"vertexPositions":[0,0,0,1,0,0,0,1,[0]]}'],
    ['a leading zero', '{"vertexPositions":[0,0,0,1,0,0,0,1,01]}'],
    ['a trailing dot', '{"vertexPositions":[0,0,0,1,0,0,0,1.,0]}'],
    ['a trailing dot before a space', '{"vertexPositions":[0,0,0,1,0,0,0,1. ,0]}'],
    ['an unknown key with a trailing dot', `{"v":1. ,${tri}}`],
    ['a dot as exponent sign', '{"vertexPositions":[0,0,0,1,0,0,0,1e.5,0]}'],
    ['a leading dot', '{"vertexPositions":[0,0,0,1,0,0,0,.5,0]}'],
    ['a plus sign', '{"vertexPositions":[0,0,0,1,0,0,0,+1,0]}'],
    ['NaN', '{"vertexPositions":[0,0,0,1,0,0,0,NaN,0]}'],
    ['Infinity', '{"vertexPositions":[0,0,0,1,0,0,0,Infinity,0]}'],
    ['-Infinity', '{"vertexPositions":[0,0,0,1,0,0,0,-Infinity,0]}'],
    ['a bare minus', '{"vertexPositions":[0,0,0,1,0,0,0,-,0]}'],
    ['an exponent without digits', '{"vertexPositions":[0,0,0,1,0,0,0,1e,0]}'],
    ['an exponent sign without digits', '{"vertexPositions":[0,0,0,1,0,0,0,1e+,0]}'],
    ['a hexadecimal number', '{"vertexPositions":[0,0,0,1,0,0,0,0x1,0]}'],
    ['a float32 overflow', '{"vertexPositions":[0,0,0,1,0,0,0,3.4028236e38,0]}'],
    ['a trailing comma in an array', '{"vertexPositions":[0,0,0,1,0,0,0,1,0,]}'],
    ['a missing comma', '{"vertexPositions":[0,0,0,1,0,0,0,1 0]}'],
    ['an unclosed array', '{"vertexPositions":[0,0,0,1,0,0,0,1,0'],
    ['an unclosed object', `{${tri}`],
    ['a trailing comma in the object', `{${tri},}`],
    ['a fractional index', `{${tri},"indices":[0,1,1.5]}`],
    ['a negative index', `{${tri},"indices":[0,1,-1]}`],
    ['an index out of range', `{${tri},"indices":[0,1,3]}`],
    ['an index out of range, indices first', `{"indices":[0,1,3],${tri}}`],
    ['a huge index', `{${tri},"indices":[0,1,4294967296]}`],
    ['an index 1e400', `{${tri},"indices":[0,1,1e400]}`],
    ['a null index', `{${tri},"indices":[0,1,null]}`],
    ['empty positions', '{"vertexPositions":[]}'],
    ['empty indices', `{${tri},"indices":[]}`],
    ['empty normals', `{${tri},"vertexNormals":[]}`],
    ['positions not a multiple of 3', '{"vertexPositions":[0,0,0,1,0,0,0,1]}'],
    ['vertices not a multiple of 3 without indices', '{"vertexPositions":[0,0,0,1,0,0]}'],
    ['indices not a multiple of 3', `{${tri},"indices":[0,1,2,0]}`],
    ['normals of the wrong length', `{${tri},"vertexNormals":[0,0,1,0,0,1]}`],
    ['texture coordinates of the wrong length', `{${tri},"vertexTextureCoords":[0,0,1,0,0,1,1]}`],
    ['trailing text', `{${tri}} x`],
    ['a second value', `{${tri}}{}`],
    ['an escaped known key', '{"vertex\\u0050ositions":[0,0,0,1,0,0,0,1,0]}'],
    ['an escaped unknown key', `{${tri},"na\\u006de":1}`],
    ['an unknown key with an object (glTF)', `{"asset":{"version":"2.0"},${tri}}`],
    ['an unknown key with an array (three.js JSON)', `{"metadata":[1],${tri}}`],
    ['a bad escape in a string', `{${tri},"name":"\\x"}`],
    ['an \\x escape with four hex digits', `{${tri},"name":"\\x0041"}`],
    ['a short \\u escape', `{${tri},"name":"\\u12"}`],
    ['a raw control character in a string', `{${tri},"name":"a\tb"}`],
    ['an unclosed string', `{${tri},"name":"abc}`],
    ['a bad literal', `{${tri},"flag":tru}`],
    ['a misspelt true', `{"flag":trve,${tri}}`],
    ['a misspelt false', `{"flag":fals3,${tri}}`],
    ['a misspelt null', `{"flag":nul1,${tri}}`],
    ['a misspelt null for an optional key', `{"indices":nul1,${tri}}`],
    ['an unknown object value whose first byte is a quote', `{"a":{",${tri}}`],
    ['an unknown key with a bad number', `{${tri},"version":01}`],
    ['a form feed as whitespace', `{\f${tri}}`],
    ['a non-breaking space as whitespace', `{\u00a0${tri}}`],
    ['a missing colon', '{"vertexPositions" [0,0,0,1,0,0,0,1,0]}'],
    ['a single-quoted key', "{'vertexPositions':[0,0,0,1,0,0,0,1,0]}"],
  ];
  it.each(declined)('declines %s', (_, input) => {
    const bytes = typeof input === 'string' ? encode(input) : input;
    expect(readCourseJsonBytes(bytes)).toBeUndefined();
  });

  it('reads the neighbours of the declined cases that the general path accepts', () => {
    for (const text of [
      `{${tri}}`,
      ` \t\r\n{ "vertexPositions" : [ 0 , 0 , 0 , 1 , 0 , 0 , 0 , 1 , 0 ] , "vertexNormals" : null } \n`,
      `{"indices":[0,1,2],${tri}}`,
      `{${tri},"indices":[-0,1.0,2e0]}`,
      `{${tri},"indices":[0E0,10E-1,2.0E+0]}`,
      `{${tri},"name":"\\"\\\\\\/\\b\\f\\n\\r\\t\\u00E9\\udead","n":-1.5E-3,"t":true,"f":false,"z":null}`,
      `{${tri},"vertexTextureCoords":[0,0,1,0,0,1],"indices":null}`,
    ]) {
      expect(expectAgree(encode(text)), text).toBe(true);
    }
  });

  it('never throws on 300 seeded random corruptions of a small file, and any mesh it reads equals the general path', () => {
    const random = prng(7);
    const base = encode(
      '{ "name": "tri \\"x\\" \\u0041", "vertexPositions": [0, -0.5, 1e-3, 1.25, 0, 0, 0, 1E+0, 0, 2, 2, 2],\n' +
        '  "vertexNormals": [0,0,1, 0,0,1, 0,0,1, 0,0,1], "vertexTextureCoords": null, "flag": true,\n' +
        '  "indices": [0, 1, 2, 2, 1, 3] }\n',
    );
    const interesting = encode('0123456789-+.eE,[]{}":\\ \nnul\u007f');
    let read = 0;
    for (let round = 0; round < 300; round++) {
      const bytes = Array.from(base);
      for (let edits = 1 + Math.floor(random() * 3); edits > 0; edits--) {
        const at = Math.floor(random() * bytes.length);
        const byte =
          random() < 0.8
            ? (interesting[Math.floor(random() * interesting.length)] as number)
            : Math.floor(random() * 256);
        const kind = random();
        if (kind < 0.5) bytes[at] = byte;
        else if (kind < 0.7) bytes.splice(at, 1);
        else if (kind < 0.9) bytes.splice(at, 0, byte);
        else bytes.length = at;
      }
      const corrupted = Uint8Array.from(bytes);
      let fast: RawMesh | undefined;
      expect(() => {
        fast = readCourseJsonBytes(corrupted);
      }).not.toThrow();
      const slow = general(corrupted);
      if (slow === undefined) {
        expect(fast).toBeUndefined();
      } else if (fast !== undefined) {
        expectSame(fast, slow);
        read++;
      }
    }
    // Some corruptions keep a valid mesh (a digit for a digit), so the comparison is exercised, not only declines.
    expect(read).toBeGreaterThan(20);
  });
});
