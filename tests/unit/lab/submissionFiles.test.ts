// Proves that a lab's hand-in is what the grading CLI reads: submissionFiles writes the config's file names with the
// sources byte for byte and bindings.json, the CLI's own readSubmission on those files in a folder gives the same
// programs and bindings, readSubmissionFiles reads them back (from a folder pick or a zip, in a top folder or not) and
// says in sentences what is missing, not UTF-8, too large or invalid, as the CLI does; and that these modules pull no
// node: module into a browser bundle. It does not grade pictures.
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, relative, resolve } from 'node:path';
import { builtinModules } from 'node:module';
import ts from 'typescript';
import { afterAll, describe, expect, it } from 'vitest';
import { checkGradingConfig } from '../../../packages/shading-viewports/src/cli/gradingConfig';
import { readSubmission } from '../../../packages/shading-viewports/src/cli/submissions';
import { DEFAULT_LAB_STATE } from '../../../packages/shading-viewports/src/lab/state/defaultLabState';
import type { LabState } from '../../../packages/shading-viewports/src/lab/state/LabState';
import {
  MAX_SUBMISSION_FILE_BYTES,
  readSubmissionFiles,
} from '../../../packages/shading-viewports/src/lab/handIn/submission/readSubmissionFiles';
import {
  submissionFiles,
  submissionZip,
} from '../../../packages/shading-viewports/src/lab/handIn/submission/submissionFiles';
import { readZip, type ZipEntry } from '../../../packages/shading-viewports/src/lab/handIn/submission/zip';

const ROOT = resolve(import.meta.dirname, '../../..');
const FIXTURES = join(ROOT, 'tests/fixtures/submissions');
const CONFIG_JSON = JSON.parse(readFileSync(join(FIXTURES, 'grading.config.json'), 'utf8'));
const DIR = mkdtempSync(join(tmpdir(), 'lab-submission-'));
afterAll(() => rmSync(DIR, { recursive: true, force: true }));
const FILE_NAMES = [
  'flat.vert.glsl',
  'flat.frag.glsl',
  'gouraud.vert.glsl',
  'gouraud.frag.glsl',
  'phong.vert.glsl',
  'phong.frag.glsl',
];
const text = (s: string) => new TextEncoder().encode(s);

/** A grading config as the CLI makes it from the fixture's, with `changes` over it. */
const config = (changes: Record<string, unknown> = {}) =>
  checkGradingConfig({ ...CONFIG_JSON, ...changes }, FIXTURES, (f) => resolve(FIXTURES, f));

/** The own-es300 fixture as a lab state, with a unicode comment and CRLF line ends added to one source. */
function fixtureState(): LabState {
  const read = (name: string) => readFileSync(join(FIXTURES, 'own-es300', name), 'utf8');
  return {
    ...structuredClone(DEFAULT_LAB_STATE),
    sources: {
      flat: { vertexShader: read('flat.vert.glsl'), fragmentShader: read('flat.frag.glsl') },
      gouraud: { vertexShader: read('gouraud.vert.glsl'), fragmentShader: read('gouraud.frag.glsl') },
      phong: {
        vertexShader: read('phong.vert.glsl'),
        fragmentShader: `// Glanzlicht — 高光 ✨\r\n${read('phong.frag.glsl').replace(/\n/g, '\r\n')}`,
      },
    },
    bindings: {
      ...CONFIG_JSON.bindings,
      uniforms: { ...CONFIG_JSON.bindings.uniforms, uAmbientWeight: 0.5, uTint: [1, 0.5, 0.25] },
    },
  };
}

/** Writes `files` into a fresh folder (under `top/` when given); the submission folder. */
function writeFolder(files: readonly ZipEntry[], name: string): string {
  const folder = join(DIR, name);
  for (const file of files) {
    mkdirSync(dirname(join(folder, file.name)), { recursive: true });
    writeFileSync(join(folder, file.name), file.bytes);
  }
  return folder;
}

describe('submissionFiles', () => {
  it("writes each model under the config's names, the sources byte for byte, then bindings.json as formatted JSON", () => {
    const state = fixtureState();
    const files = submissionFiles(state);
    expect(files.map((f) => f.name)).toEqual([...FILE_NAMES, 'bindings.json']);
    for (const name of FILE_NAMES.slice(0, 5))
      expect(
        Buffer.from(files.find((f) => f.name === name)!.bytes).equals(readFileSync(join(FIXTURES, 'own-es300', name))),
        name,
      ).toBe(true);
    const bindings = new TextDecoder().decode(files.at(-1)!.bytes);
    expect(JSON.parse(bindings)).toStrictEqual(state.bindings);
    expect(bindings).toContain('\n  "attributes": {\n    "aPosition": "position",');
    // A config's own names, and a model without sources left out.
    const renamed = submissionFiles(
      { ...state, sources: { phong: state.sources.phong! } },
      { phong: { vertex: 'p.vs', fragment: 'shaders/p.fs' } },
    );
    expect(renamed.map((f) => f.name)).toEqual(['p.vs', 'shaders/p.fs', 'bindings.json']);
  });

  it("is read by the CLI's own readSubmission as the same programs and bindings", () => {
    const state = fixtureState();
    const folder = writeFolder(submissionFiles(state), 'cli-read');
    const submission = readSubmission(folder, config({ bindings: undefined }));
    expect(submission.errors).toEqual({});
    for (const model of ['flat', 'gouraud', 'phong'] as const) {
      const { vertexShader, fragmentShader, bindings } = submission.programs[model]!;
      expect({ vertexShader, fragmentShader }, model).toStrictEqual(state.sources[model]);
      expect(bindings, model).toStrictEqual(state.bindings);
    }
    // With the course's bindings in the config, the hand-in's own win name by name (the CLI's merge).
    const merged = readSubmission(folder, config()).programs.phong!.bindings!;
    expect(merged.uniforms).toStrictEqual(state.bindings.uniforms);
  });

  it('round-trips through readSubmissionFiles: files, a folder pick (webkitRelativePath), a zip with a top folder', async () => {
    const state = fixtureState();
    const expected = { sources: state.sources, bindings: state.bindings, problems: [] };
    expect(readSubmissionFiles(submissionFiles(state))).toStrictEqual({ ...expected, folder: '' });
    const picked = submissionFiles(state).map((f) => ({ ...f, name: `hw3/${f.name}` }));
    picked.push(
      { name: 'hw3/.DS_Store', bytes: new Uint8Array([0, 1, 2]) },
      { name: 'hw3/README.md', bytes: text('notes') },
    );
    expect(readSubmissionFiles(picked)).toStrictEqual({ ...expected, folder: 'hw3/' });
    const zip = await submissionZip(state);
    expect(readSubmissionFiles(await readZip(zip), config().models)).toStrictEqual({ ...expected, folder: '' });
    const nested = submissionFiles(state).flatMap((f) => [
      { name: `alice-hw3/${f.name}`, bytes: f.bytes },
      { name: `__MACOSX/alice-hw3/._${f.name}`, bytes: new Uint8Array([0xff, 0xfe]) },
    ]);
    expect(readSubmissionFiles(nested)).toStrictEqual({ ...expected, folder: 'alice-hw3/' });
  });

  it('reads an empty source and a program without bindings.json (no bindings)', () => {
    const state: LabState = {
      ...structuredClone(DEFAULT_LAB_STATE),
      models: ['phong'],
      sources: { phong: { vertexShader: '', fragmentShader: 'x' } },
    };
    const files = submissionFiles(state).filter((f) => f.name !== 'bindings.json');
    expect(readSubmissionFiles(files)).toStrictEqual({
      sources: state.sources,
      bindings: {},
      folder: '',
      problems: [],
    });
  });
});

describe('readSubmissionFiles: problems, as sentences', () => {
  const files = () => submissionFiles(fixtureState());
  const one = (problems: string[]) => {
    expect(problems).toHaveLength(1);
    expect(problems[0]).toMatch(/^[^\n]+\.$/);
    return problems[0] as string;
  };

  it("a missing file (with the config's models), a model with one of its two files (without)", () => {
    const without = files().filter((f) => f.name !== 'gouraud.frag.glsl');
    const withConfig = readSubmissionFiles(without, config().models);
    expect(one(withConfig.problems)).toBe(
      'gouraud.frag.glsl is missing, so the gouraud model has no program; add it and pick the files again.',
    );
    expect(Object.keys(withConfig.sources)).toEqual(['flat', 'phong']);
    expect(one(readSubmissionFiles(without).problems)).toContain('gouraud.frag.glsl is missing');
    const onlyPhong = files().filter((f) => f.name.startsWith('phong'));
    expect(readSubmissionFiles(onlyPhong).problems).toEqual([]);
    expect(readSubmissionFiles(onlyPhong, config().models).problems).toEqual([
      'flat.vert.glsl and flat.frag.glsl are missing, so the flat model has no program; add them and pick the files again.',
      'gouraud.vert.glsl and gouraud.frag.glsl are missing, so the gouraud model has no program; add them and pick the files again.',
    ]);
    expect(one(readSubmissionFiles([{ name: 'notes.txt', bytes: text('x') }]).problems)).toContain(
      'No shader files were found',
    );
  });

  it("not UTF-8, and too large at the CLI's own limit (256 kB: the CLI and the lab agree on both sides of it)", () => {
    const bad = files().map((f) =>
      f.name === 'flat.vert.glsl' ? { ...f, bytes: new Uint8Array([0x2f, 0x2f, 0xe9, 0x0a]) } : f,
    );
    const read = readSubmissionFiles(bad);
    expect(one(read.problems)).toBe(
      'flat.vert.glsl holds bytes that are not UTF-8 text; save it as UTF-8 and pick it again.',
    );
    expect(read.sources.flat).toBeUndefined();
    expect(readSubmission(writeFolder(bad, 'cli-utf8'), config()).errors.flat?.code).toBe('NOT_UTF8');
    for (const size of [256 * 1024, 256 * 1024 + 1]) {
      // Code, then a comment to the size: a file of comment alone is EMPTY_SOURCE, a rule of its own.
      const code = 'void main() {}\n';
      const body = code + '/'.repeat(size - code.length);
      const sized = files().map((f) => (f.name === 'phong.frag.glsl' ? { ...f, bytes: text(body) } : f));
      const lab = readSubmissionFiles(sized).problems;
      const cli = readSubmission(writeFolder(sized, `cli-size-${size}`), config()).errors.phong?.code;
      expect([lab.length, cli], String(size)).toEqual(size > 256 * 1024 ? [1, 'FILE_TOO_LARGE'] : [0, undefined]);
    }
    expect(MAX_SUBMISSION_FILE_BYTES).toBe(262144);
  });

  it("invalid bindings.json: not JSON, or refused by the CLI's own validation (the same sentence)", () => {
    const withBindings = (json: string) =>
      files().map((f) => (f.name === 'bindings.json' ? { ...f, bytes: text(json) } : f));
    expect(one(readSubmissionFiles(withBindings('{ "uniforms": ')).problems)).toBe(
      'bindings.json is not valid JSON; fix it and pick the files again.',
    );
    const wrong = withBindings('{ "uniforms": { "uM": "modelMatrixx" } }');
    const lab = readSubmissionFiles(wrong);
    expect(lab.bindings).toEqual({});
    expect(Object.keys(lab.sources)).toHaveLength(3);
    const cli = readSubmission(writeFolder(wrong, 'cli-bindings'), config()).errors.phong!;
    expect(cli.code).toBe('BINDINGS_INVALID');
    expect(one(lab.problems)).toBe(`${cli.message.replace('cli-bindings/', '')}; fix it and pick the files again.`);
  });

  it('two hand-ins in one pick: the first is read, and the problem says so', () => {
    const two = files().flatMap((f) => [
      { ...f, name: `bob/${f.name}` },
      { ...f, name: `alice/${f.name}` },
    ]);
    const read = readSubmissionFiles(two);
    expect(read.folder).toBe('alice/');
    expect(one(read.problems)).toBe(
      "These files hold more than one hand-in (alice/, bob/); alice/ was read, pick one student's folder to read another.",
    );
  });
});

describe("the lab's share and hand-in modules in a browser", () => {
  /** Every bare import (a package or node: module) of `entry` and the files it imports, transitively. */
  function bareImports(entry: string): Set<string> {
    const bare = new Set<string>();
    const seen = new Set<string>();
    const visit = (file: string) => {
      if (seen.has(file)) return;
      seen.add(file);
      for (const { fileName } of ts.preProcessFile(readFileSync(file, 'utf8'), true, true).importedFiles) {
        if (!fileName.startsWith('.')) bare.add(fileName);
        else if (!/\.(glsl|json)(\?|$)|\?/.test(fileName)) {
          const base = resolve(dirname(file), fileName);
          const found = [`${base}.ts`, `${base}.tsx`, `${base}/index.ts`].find((f) => ts.sys.fileExists(f));
          if (found) visit(found);
        }
      }
    };
    visit(entry);
    return bare;
  }
  const SRC = join(ROOT, 'packages/shading-viewports/src');
  const nodeOnly = (specifier: string) =>
    specifier.startsWith('node:') || builtinModules.includes(specifier.split('/')[0] as string);

  it("import no node: module, however deep (and the check finds the CLI's node:fs)", () => {
    for (const entry of [
      'lab/handIn/share/labLink.ts',
      'lab/handIn/submission/zip.ts',
      'lab/handIn/submission/submissionFiles.ts',
      'lab/handIn/submission/readSubmissionFiles.ts',
    ]) {
      expect([...bareImports(join(SRC, entry))].filter(nodeOnly), relative(SRC, entry)).toEqual([]);
    }
    expect([...bareImports(join(SRC, 'cli/submissions.ts'))].filter(nodeOnly)).toContain('node:fs');
  });
});
