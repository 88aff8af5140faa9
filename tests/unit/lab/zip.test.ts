// Proves that writeZip's zips are read by independent readers (Python's zipfile with testzip(), Info-ZIP's `unzip -t`
// when the machine has it), that readZip reads zips made by Python and Info-ZIP's `zip` (stored, deflated, with data
// descriptors, from a pipe), that CRC-32 agrees with Node's zlib, and that readZip refuses with a sentence what it must:
// not a zip, cut, encrypted, zip64, another method, too large, too many files, unsafe names, a wrong checksum, and that
// random damage never crashes it. It does not test zips over 4 GiB or the browsers' own CompressionStream.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { crc32 as zlibCrc32 } from 'node:zlib';
import { afterAll, describe, expect, it } from 'vitest';
import { crc32 } from '../../../packages/shading-viewports/src/lab/handIn/submission/crc32';
import { readZip, writeZip, type ZipEntry } from '../../../packages/shading-viewports/src/lab/handIn/submission/zip';
import { ZipError } from '../../../packages/shading-viewports/src/lab/handIn/submission/ZipError';
import { seededRandom } from '../../oracles/seededRandom';

const DIR = mkdtempSync(join(tmpdir(), 'lab-zip-'));
afterAll(() => rmSync(DIR, { recursive: true, force: true }));
const has = (tool: string) => spawnSync('sh', ['-c', `command -v ${tool}`]).status === 0;
const text = (s: string) => new TextEncoder().encode(s);

/** Runs Python with `script`; `sys.argv[1:]` are `args`; its stdout. */
const python = (script: string, ...args: string[]) =>
  execFileSync('python3', ['-c', script, ...args], { encoding: 'utf8' });

/** Python's zipfile reading `file`: testzip()'s verdict, and each entry's name, flags, method and bytes (hex). */
function pythonReads(file: string): {
  bad: string | null;
  entries: { name: string; flags: number; method: number; hex: string }[];
} {
  const out = python(
    `import json, sys, zipfile
z = zipfile.ZipFile(sys.argv[1])
print(json.dumps({"bad": z.testzip(), "entries": [{"name": i.filename, "flags": i.flag_bits, "method": i.compress_type, "hex": z.read(i).hex()} for i in z.infolist()]}))`,
    file,
  );
  return JSON.parse(out);
}

/** Python's zipfile writing `entries` (name → text) with `method` ('stored' | 'deflated' | 'bzip2' | 'lzma'); the zip's bytes. */
function pythonZip(entries: Record<string, string>, method: string, options = ''): Uint8Array {
  const file = join(DIR, `py-${method}-${Math.random().toString(36).slice(2)}.zip`);
  python(
    `import json, sys, zipfile
m = {"stored": zipfile.ZIP_STORED, "deflated": zipfile.ZIP_DEFLATED, "bzip2": zipfile.ZIP_BZIP2, "lzma": zipfile.ZIP_LZMA}[sys.argv[2]]
with zipfile.ZipFile(sys.argv[1], "w", m${options}) as z:
    for name, data in json.loads(sys.argv[3]).items():
        z.writestr(name, data.encode("utf-8"))`,
    file,
    method,
    JSON.stringify(entries),
  );
  return new Uint8Array(readFileSync(file));
}

/** What readZip says of `bytes`: the ZipError's sentence (any other error fails the test). */
async function refusal(bytes: Uint8Array, limits = {}): Promise<string> {
  try {
    await readZip(bytes, limits);
  } catch (error) {
    expect(error).toBeInstanceOf(ZipError);
    return (error as Error).message;
  }
  throw new Error('the zip was not refused');
}

const asText = (entries: ZipEntry[]) =>
  Object.fromEntries(entries.map((e) => [e.name, new TextDecoder().decode(e.bytes)]));
const SOURCES = {
  'phong.vert.glsl': '#version 300 es\r\n// Schattierung — 陰影\r\nin vec3 aPosition;\r\n'.repeat(20),
  'empty.glsl': '',
  'sub/dir/ü ñ.frag.glsl': 'void main() {}\n',
};

describe('crc32', () => {
  it('agrees with Node zlib and the check value of CRC-32/ISO-HDLC ("123456789" → 0xCBF43926)', () => {
    expect(crc32(text('123456789'))).toBe(0xcbf43926);
    expect(crc32(new Uint8Array(0))).toBe(0);
    const random = seededRandom(7);
    const bytes = Uint8Array.from({ length: 5000 }, () => Math.floor(random() * 256));
    expect(crc32(bytes)).toBe(zlibCrc32(bytes));
  });
});

describe('writeZip', () => {
  it('writes a zip Python reads back exactly: testzip() clean, UTF-8 flag, deflated or stored as smaller', async () => {
    const random = seededRandom(3);
    const noise = Uint8Array.from({ length: 3000 }, () => Math.floor(random() * 256));
    const files = [
      ...Object.entries(SOURCES).map(([name, s]) => ({ name, bytes: text(s) })),
      { name: 'noise.bin', bytes: noise },
    ];
    const zip = await writeZip(files, new Date(2026, 11, 22, 10, 30, 14));
    const file = join(DIR, 'ours.zip');
    writeFileSync(file, zip);
    const read = pythonReads(file);
    expect(read.bad).toBeNull();
    expect(read.entries.map((e) => e.name)).toEqual(files.map((f) => f.name));
    for (const [i, entry] of read.entries.entries()) {
      expect(entry.hex, entry.name).toBe(Buffer.from(files[i]!.bytes).toString('hex'));
      expect(entry.flags & 0x800, entry.name).toBe(0x800);
    }
    // The repeated source shrinks (deflate, 8); the empty file, a 15-byte line and the noise do not (stored, 0).
    expect(read.entries.map((e) => e.method)).toEqual([8, 0, 0, 0]);
    const date = python('import sys, zipfile; print(list(zipfile.ZipFile(sys.argv[1]).infolist()[0].date_time))', file);
    expect(JSON.parse(date)).toEqual([2026, 12, 22, 10, 30, 14]);
  });

  it.runIf(has('unzip'))('writes a zip that `unzip -t` finds without errors, with its names', async () => {
    const file = join(DIR, 'ours-unzip.zip');
    writeFileSync(file, await writeZip(Object.entries(SOURCES).map(([name, s]) => ({ name, bytes: text(s) }))));
    const out = execFileSync('unzip', ['-t', file], { encoding: 'utf8' });
    expect(out).toContain('No errors detected');
    expect(execFileSync('unzip', ['-Z1', file], { encoding: 'utf8' }).split('\n').filter(Boolean)).toEqual(
      Object.keys(SOURCES),
    );
  });

  it('is read back by readZip, and refuses unsafe or repeated names', async () => {
    const files = Object.entries(SOURCES).map(([name, s]) => ({ name, bytes: text(s) }));
    expect(asText(await readZip(await writeZip(files)))).toEqual(SOURCES);
    for (const name of ['../up.glsl', '/etc/passwd', 'C:\\x.glsl', 'a/../../b', '']) {
      await expect(writeZip([{ name, bytes: text('x') }]), name).rejects.toThrow(ZipError);
    }
    await expect(
      writeZip([
        { name: 'a', bytes: text('x') },
        { name: 'a', bytes: text('y') },
      ]),
    ).rejects.toThrow('two files are named "a"');
  });
});

describe('readZip', () => {
  it('reads zips Python wrote, stored and deflated, with a folder entry left out', async () => {
    for (const method of ['stored', 'deflated']) {
      const bytes = pythonZip({ 'hw3/': '', ...SOURCES }, method);
      expect(asText(await readZip(bytes)), method).toEqual(SOURCES);
    }
  });

  it('reads a zip with data descriptors (Python writing to a pipe, as Finder and Windows write them)', async () => {
    const out = execFileSync('python3', [
      '-c',
      `import json, sys, zipfile
class Pipe:
    def __init__(self, f): self.f, self.n = f, 0
    def write(self, b): self.n += len(b); return self.f.write(b)
    def tell(self): return self.n
    def flush(self): self.f.flush()
with zipfile.ZipFile(Pipe(sys.stdout.buffer), "w", zipfile.ZIP_DEFLATED) as z:
    for name, data in json.loads(sys.argv[1]).items():
        z.writestr(name, data.encode("utf-8"))`,
      JSON.stringify(SOURCES),
    ]);
    const bytes = new Uint8Array(out);
    // The first local header's flag bit 3: its sizes and CRC come after the data, zeros here.
    const view = new DataView(bytes.buffer, bytes.byteOffset);
    expect(view.getUint16(6, true) & 0x08).toBe(0x08);
    expect(asText(await readZip(bytes))).toEqual(SOURCES);
  });

  it.runIf(has('zip'))(
    'reads zips Info-ZIP `zip` made, from files and streamed to a pipe (data descriptors)',
    async () => {
      const folder = mkdtempSync(join(DIR, 'zipsrc-'));
      writeFileSync(join(folder, 'phong.vert.glsl'), SOURCES['phong.vert.glsl']);
      writeFileSync(join(folder, 'empty.glsl'), '');
      execFileSync('zip', ['-q', '-r', join(DIR, 'infozip.zip'), '.'], { cwd: folder });
      const expected = { 'phong.vert.glsl': SOURCES['phong.vert.glsl'], 'empty.glsl': '' };
      expect(asText(await readZip(new Uint8Array(readFileSync(join(DIR, 'infozip.zip')))))).toEqual(expected);
      const piped = new Uint8Array(
        execFileSync('sh', ['-c', 'zip -q - phong.vert.glsl empty.glsl | cat'], { cwd: folder }),
      );
      expect(new DataView(piped.buffer, piped.byteOffset).getUint16(6, true) & 0x08).toBe(0x08);
      expect(asText(await readZip(piped))).toEqual(expected);
    },
  );

  it('refuses what is not a zip, or a zip cut short', async () => {
    expect(await refusal(text('#version 300 es\nvoid main() {}\n'))).toBe(
      'this file is not a zip; hand in a .zip file, or pick the folder itself',
    );
    expect(await refusal(new Uint8Array(0))).toContain('not a zip');
    const zip = await writeZip([{ name: 'a.glsl', bytes: text('void main() {}'.repeat(50)) }]);
    expect(await refusal(zip.slice(0, zip.length - 10))).toContain(
      'this zip is damaged (its end is missing: it was cut short)',
    );
    expect(await refusal(zip.slice(0, 40))).toContain('cut short');
  });

  it.runIf(has('zip'))('refuses an encrypted zip (zip -P)', async () => {
    const folder = mkdtempSync(join(DIR, 'enc-'));
    writeFileSync(join(folder, 'phong.frag.glsl'), 'void main() {}\n');
    execFileSync('zip', ['-q', '-P', 'secret', join(folder, 'enc.zip'), 'phong.frag.glsl'], { cwd: folder });
    expect(await refusal(new Uint8Array(readFileSync(join(folder, 'enc.zip'))))).toBe(
      '"phong.frag.glsl" in this zip is encrypted; make the zip again without a password',
    );
  });

  it('refuses a zip64 archive (Python, 65 536 entries) and other methods (bzip2, LZMA)', async () => {
    const file = join(DIR, 'zip64.zip');
    python(
      `import sys, zipfile
with zipfile.ZipFile(sys.argv[1], "w") as z:
    for i in range(65536): z.writestr(str(i), b"")`,
      file,
    );
    expect(await refusal(new Uint8Array(readFileSync(file)))).toContain('this zip is a zip64 archive');
    expect(await refusal(pythonZip({ 'a.glsl': 'x' }, 'bzip2'))).toContain(
      '"a.glsl" in this zip is packed with bzip2, which the lab does not read',
    );
    expect(await refusal(pythonZip({ 'a.glsl': 'x' }, 'lzma'))).toContain('packed with LZMA');
  });

  it('refuses a file over the size limit, too many files, and a file that holds more than it says (a bomb)', async () => {
    const zeros = new Uint8Array((1 << 20) + 1);
    const big = await writeZip([{ name: 'big.bin', bytes: zeros }]);
    expect(big.length).toBeLessThan(5000);
    expect(await refusal(big)).toBe(
      `"big.bin" in this zip has ${zeros.length} bytes, more than the 1048576 one file may have; leave it out of the zip`,
    );
    expect(await readZip(big, { maxFileBytes: 2 << 20 })).toHaveLength(1);
    const many = pythonZip(Object.fromEntries(Array.from({ length: 201 }, (_, i) => [`f${i}.glsl`, 'x'])), 'stored');
    expect(await refusal(many)).toContain('this zip holds 201 entries, more than the 200 a hand-in may have');
    expect(await refusal(pythonZip({ a: 'x', b: 'y', c: 'z' }, 'stored'), { maxFiles: 2 })).toContain('3 entries');
    expect(
      await refusal(pythonZip({ a: 'x'.repeat(600), b: 'y'.repeat(600) }, 'deflated'), { maxTotalBytes: 1000 }),
    ).toContain('come to more than 1000 bytes');
    // The central directory claims 10 bytes; the data unpacks to 1000: refused as soon as the 11th byte comes out.
    const bomb = await writeZip([{ name: 'a.glsl', bytes: text('a'.repeat(1000)) }]);
    const view = new DataView(bomb.buffer);
    const central = bomb.length - 22 - 46 - 'a.glsl'.length;
    expect(view.getUint32(central, true)).toBe(0x02014b50);
    view.setUint32(central + 24, 10, true);
    expect(await refusal(bomb)).toContain('"a.glsl" holds more than the 10 bytes it says');
  });

  it('refuses names that are absolute or climb with "..", and a file whose bytes fail their CRC-32', async () => {
    expect(await refusal(pythonZip({ '../evil.glsl': 'x' }, 'stored'))).toBe(
      'this zip holds "../evil.glsl", a path that climbs out of its folder with ".."; zip the folder\'s files with names inside it',
    );
    expect(await refusal(pythonZip({ '/etc/cron.d/x': 'x' }, 'stored'))).toContain('an absolute path');
    expect(await refusal(pythonZip({ 'C:/x.glsl': 'x' }, 'stored'))).toContain('an absolute path');
    const zip = pythonZip({ 'a.glsl': 'void main() {}' }, 'stored');
    const first = 30 + 'a.glsl'.length; // Python writes no extra field here: the data follows the name
    zip[first] = (zip[first] as number) ^ 1;
    expect(await refusal(zip)).toContain('this zip is damaged ("a.glsl" does not match its checksum)');
  });

  it('never crashes on damage: random cuts and changed bytes are read or refused with a ZipError', async () => {
    const zip = await writeZip(Object.entries(SOURCES).map(([name, s]) => ({ name, bytes: text(s) })));
    const random = seededRandom(1919);
    for (let i = 0; i < 300; i++) {
      const damaged = zip.slice(0, i % 3 === 0 ? Math.floor(random() * zip.length) : zip.length);
      for (let k = 0; k < 1 + (i % 4); k++) damaged[Math.floor(random() * damaged.length)] = Math.floor(random() * 256);
      await readZip(damaged).then(
        (entries) => expect(Array.isArray(entries)).toBe(true),
        (error) => expect(error).toBeInstanceOf(ZipError),
      );
    }
    for (let i = 0; i < 100; i++) {
      const garbage = Uint8Array.from({ length: Math.floor(random() * 200) }, () => Math.floor(random() * 256));
      await expect(readZip(garbage)).rejects.toThrow(ZipError);
    }
  });
});
