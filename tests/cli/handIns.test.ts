// Proves that what students really hand in becomes a coded error with a sentence for that submission, never a crash
// nor a file's text in the results: links and #includes reaching outside the folder, a bindings.json linked to a
// system file, a huge file, bytes that are not UTF-8, an empty folder, a source of no code (EMPTY_SOURCE), and files
// misplaced (a sub-folder, another case, a zip) with what was found; that an #include of the student's own file is
// put in its place, a zip's single top folder (beside __MACOSX/ and .DS_Store) is graded, and every name gets output
// files of its own. It reads folders only (the endless loop is tests/cli/courseFolder.test.ts's, in Chromium; the
// careless class, graded in Chromium, is tests/cli/carelessClass.test.ts).
import { mkdirSync, mkdtempSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { checkGradingConfig } from '../../packages/shading-viewports/src/cli/gradingConfig';
import { cleanName, nameHash, outputNames } from '../../packages/shading-viewports/src/cli/outputNames';
import { findSubmissionFolders, readSubmission } from '../../packages/shading-viewports/src/cli/submissions';
import { emptySource } from '../../packages/shading-viewports/src/programs/emptySource';

const config = checkGradingConfig(
  {
    models: {
      phong: { vertex: 'phong.vert.glsl', fragment: 'phong.frag.glsl' },
      flat: { vertex: 'flat.vert.glsl', fragment: 'flat.frag.glsl' },
    },
    scenes: [{ mesh: 'teapot', width: 100, height: 100 }],
  },
  '/course',
  (f) => f,
);
const VERTEX = 'void main() { gl_Position = vec4(0.0); }\n';
let klass = '';
let secret = '';

/** A submission folder with these files (a string is its text; a Buffer its bytes). */
function hand(name: string, files: Record<string, string | Buffer>): string {
  const folder = join(klass, name);
  mkdirSync(folder, { recursive: true });
  for (const [file, content] of Object.entries(files)) {
    mkdirSync(join(folder, file, '..'), { recursive: true });
    writeFileSync(join(folder, file), content);
  }
  return folder;
}

beforeAll(() => {
  klass = mkdtempSync(join(tmpdir(), 'hand-ins-'));
  secret = join(mkdtempSync(join(tmpdir(), 'outside-')), 'passwd');
  writeFileSync(secret, 'root:x:0:0:root:/root:/bin/bash\n');
});
afterAll(() => {
  rmSync(klass, { recursive: true, force: true });
  rmSync(join(secret, '..'), { recursive: true, force: true });
});

describe('what students hand in', () => {
  it('refuses a shader linked to a file outside the folder, and grades the model it does not concern', () => {
    const folder = hand('linker', {
      'phong.vert.glsl': VERTEX,
      'flat.vert.glsl': VERTEX,
      'flat.frag.glsl': 'void main() {}\n',
    });
    symlinkSync(secret, join(folder, 'phong.frag.glsl'));
    const read = readSubmission(folder, config);
    expect(read.errors.phong?.code).toBe('OUTSIDE_FOLDER');
    expect(read.errors.phong?.message).toBe(
      'phong.frag.glsl is a link to a file outside the submission folder; hand in the file itself',
    );
    expect(read.programs.flat?.fragmentShader).toBe('void main() {}\n');
  });

  it('never puts the text of a bindings.json linked to a system file into an error', () => {
    const folder = hand('bindings-link', { 'phong.vert.glsl': VERTEX, 'phong.frag.glsl': VERTEX });
    symlinkSync(secret, join(folder, 'bindings.json'));
    const read = readSubmission(folder, config);
    expect(read.errors.phong?.code).toBe('OUTSIDE_FOLDER');
    expect(JSON.stringify(read)).not.toContain('root:x');
    // Inside the folder but not JSON: named, not quoted.
    writeFileSync(
      join(hand('bad-json', { 'phong.vert.glsl': VERTEX, 'phong.frag.glsl': VERTEX }), 'bindings.json'),
      'root:x:0:0 not json',
    );
    const bad = readSubmission(join(klass, 'bad-json'), config);
    expect([bad.errors.phong?.code, bad.errors.phong?.message]).toEqual([
      'BINDINGS_INVALID',
      'bad-json/bindings.json is not valid JSON',
    ]);
  });

  it("refuses an #include that reaches outside the folder, and puts the student's own included file in place", () => {
    const out = readSubmission(
      hand('includer', {
        'phong.vert.glsl': VERTEX,
        'phong.frag.glsl': '#include "../../../../etc/passwd"\nvoid main() {}\n',
      }),
      config,
    );
    expect(out.errors.phong?.code).toBe('OUTSIDE_FOLDER');
    expect(out.errors.phong?.message).toBe(
      'phong.frag.glsl includes "../../../../etc/passwd", which is outside the submission folder',
    );
    const own = readSubmission(
      hand('own-include', {
        'phong.vert.glsl': VERTEX,
        'phong.frag.glsl': '#include "lib/light.glsl"\nvoid main() {}\n',
        'lib/light.glsl': 'float light() { return 1.0; }',
      }),
      config,
    );
    expect(own.errors.phong).toBeUndefined();
    expect(own.programs.phong?.fragmentShader).toBe('float light() { return 1.0; }\nvoid main() {}\n');
    // The package's own includes are left for the package.
    const ours = readSubmission(
      hand('package-include', {
        'phong.vert.glsl': VERTEX,
        'phong.frag.glsl': '#include "lighting.glsl"\nvoid main() {}\n',
      }),
      config,
    );
    expect(ours.programs.phong?.fragmentShader).toBe('#include "lighting.glsl"\nvoid main() {}\n');
  });

  it('refuses includes that loop or nest too deep with the package’s one resolution, naming the chain', () => {
    const loop = readSubmission(
      hand('include-loop', {
        'phong.vert.glsl': VERTEX,
        'phong.frag.glsl': '#include "lib/a.glsl"\nvoid main() {}\n',
        'lib/a.glsl': '#include "../phong.frag.glsl"\n',
      }),
      config,
    );
    expect(loop.errors.phong).toMatchObject({
      code: 'SHADER_COMPILE',
      message:
        'phong.frag.glsl: includes loop back to "phong.frag.glsl" (phong.frag.glsl → lib/a.glsl → phong.frag.glsl)',
    });
    const chain = Object.fromEntries(
      Array.from({ length: 9 }, (_, i) => [`f${i + 1}.glsl`, i < 8 ? `#include "f${i + 2}.glsl"\n` : 'x\n']),
    );
    const deep = readSubmission(
      hand('include-deep', { 'phong.vert.glsl': VERTEX, 'phong.frag.glsl': '#include "f1.glsl"\n', ...chain }),
      config,
    );
    expect(deep.errors.phong?.code).toBe('SHADER_COMPILE');
    expect(deep.errors.phong?.message).toMatch(/^phong\.frag\.glsl: includes nested more than 8 deep \(phong\.frag/);
  });

  it('refuses a huge file and bytes that are not UTF-8, with a sentence each', () => {
    const huge = readSubmission(
      hand('huge', { 'phong.vert.glsl': VERTEX, 'phong.frag.glsl': `// ${'x'.repeat(300_000)}\n` }),
      config,
    );
    expect(huge.errors.phong?.code).toBe('FILE_TOO_LARGE');
    expect(huge.errors.phong?.message).toBe(
      'phong.frag.glsl has 300004 bytes, more than the 262144 a program may have',
    );
    const latin1 = readSubmission(
      hand('latin1', {
        'phong.vert.glsl': VERTEX,
        'phong.frag.glsl': Buffer.from('// caf\xe9\nvoid main() {}\n', 'latin1'),
      }),
      config,
    );
    expect([latin1.errors.phong?.code, latin1.errors.phong?.message]).toEqual([
      'NOT_UTF8',
      'phong.frag.glsl holds bytes that are not UTF-8 text; save it as UTF-8',
    ]);
  });

  it('takes an empty folder for a submission with nothing handed in, alone or in a class', () => {
    const empty = join(klass, 'zz-empty');
    mkdirSync(empty);
    expect(findSubmissionFolders([empty], config)).toEqual([empty]);
    expect(findSubmissionFolders([klass], config)).toContain(empty);
    const read = readSubmission(empty, config);
    expect([read.errors.phong?.code, read.errors.flat?.code, read.errors.phong?.message]).toEqual([
      'EMPTY_FOLDER',
      'EMPTY_FOLDER',
      'zz-empty is an empty folder: nothing was handed in',
    ]);
  });
});

describe('no source, no marks', () => {
  it('tells empty, whitespace and comment-only sources from code', () => {
    expect(
      ['', ' \n\t\r\n', '\uFEFF\n', '// a\n/* b\n c */\n', '/* never closed\nvoid main() {}'].map(emptySource),
    ).toEqual(['empty', 'whitespace', 'whitespace', 'comments', 'comments']);
    expect(
      ['void main() {}', '// x\nvoid main() {}', '/* a */ precision highp float;', '#version 300 es'].map(emptySource),
    ).toEqual([null, null, null, null]);
  });

  it('makes a model whose vertex or fragment source is empty, whitespace or comments EMPTY_SOURCE, naming the file', () => {
    const read = (name: string, files: Record<string, string>) =>
      readSubmission(hand(name, { 'flat.vert.glsl': VERTEX, 'flat.frag.glsl': 'void main() {}\n', ...files }), config);
    const empty = read('empty-frag', { 'phong.vert.glsl': VERTEX, 'phong.frag.glsl': '' });
    expect(empty.errors.phong).toEqual({
      code: 'EMPTY_SOURCE',
      message: 'empty-frag/phong.frag.glsl is empty: the phong model earns no points',
      log: '',
    });
    expect(empty.programs.phong).toBeUndefined();
    expect(empty.errors.flat).toBeUndefined();
    expect(
      read('blank-vert', { 'phong.vert.glsl': '  \n\n', 'phong.frag.glsl': 'void main() {}' }).errors.phong?.message,
    ).toBe('blank-vert/phong.vert.glsl holds only whitespace: the phong model earns no points');
    expect(
      read('commented', { 'phong.vert.glsl': '// TODO\n', 'phong.frag.glsl': '/* write the Phong model here */\n' })
        .errors.phong?.message,
    ).toBe(
      'commented/phong.vert.glsl holds only comments, and commented/phong.frag.glsl holds only comments: the phong model earns no points',
    );
    // An #include of the student's own empty file is no code either.
    expect(
      read('included-nothing', {
        'phong.vert.glsl': VERTEX,
        'phong.frag.glsl': '#include "mine.glsl"\n',
        'mine.glsl': '',
      }).errors.phong?.code,
    ).toBe('EMPTY_SOURCE');
  });
});

describe('hand-ins as students make them', () => {
  const good = { 'phong.vert.glsl': VERTEX, 'phong.frag.glsl': 'void main() {}\n' };

  it("grades a zip's single top folder, beside __MACOSX/ and .DS_Store, as one submission", () => {
    // Gradescope's /autograder/submission of a zip made by macOS's Finder.
    const upload = hand('mac-zip', {
      ...Object.fromEntries(Object.entries(good).map(([f, t]) => [`hw3/${f}`, t])),
      'hw3/.DS_Store': 'x',
      '__MACOSX/hw3/._phong.frag.glsl': 'x',
      '.DS_Store': 'x',
    });
    expect(findSubmissionFolders([upload], config)).toEqual([join(upload, 'hw3')]);
    // As one student's folder of a class: graded from its top folder.
    const read = readSubmission(upload, config);
    expect(read.errors.phong).toBeUndefined();
    expect(read.programs.phong?.fragmentShader).toBe('void main() {}\n');
    expect(read.errors.flat?.message).toBe(
      'mac-zip has no hw3/flat.vert.glsl and no hw3/flat.frag.glsl: the flat model is not graded; it holds hw3/phong.frag.glsl, hw3/phong.vert.glsl',
    );
    // __MACOSX/ alone is nothing handed in.
    expect(
      readSubmission(hand('only-macosx', { '__MACOSX/._x': 'x', '.DS_Store': 'x' }), config).errors.phong?.code,
    ).toBe('EMPTY_FOLDER');
  });

  it('grades the files beside a left-over zip, and names a zip, a sub-folder and another case where the files are not', () => {
    const leftOver = readSubmission(hand('left-over-zip', { ...good, 'hw3.zip': 'PK' }), config);
    expect(leftOver.errors.phong).toBeUndefined();
    expect(readSubmission(hand('zip-only', { 'hw3.zip': 'PK' }), config).errors.phong?.message).toBe(
      'zip-only has no phong.vert.glsl and no phong.frag.glsl: the phong model is not graded; found hw3.zip: archives are not unpacked; hand in the files it holds',
    );
    const sub = readSubmission(
      hand('sub-folder', { 'README.md': '#', 'src/phong.vert.glsl': VERTEX, 'src/phong.frag.glsl': 'x' }),
      config,
    );
    expect(sub.errors.phong?.message).toBe(
      'sub-folder has no phong.vert.glsl and no phong.frag.glsl: the phong model is not graded; found src/phong.vert.glsl: files are read at the top of the folder, or of its one folder if it holds nothing else; found src/phong.frag.glsl: files are read at the top of the folder, or of its one folder if it holds nothing else',
    );
    const cased = readSubmission(
      hand('wrong-case', { 'phong.vert.glsl': VERTEX, 'Phong.frag.glsl': 'void main() {}' }),
      config,
    );
    expect([cased.errors.phong?.code, cased.errors.phong?.message]).toEqual([
      'MISSING_FILES',
      'wrong-case has no phong.frag.glsl: the phong model is not graded; found Phong.frag.glsl: the config names phong.frag.glsl',
    ]);
  });
});

describe('distinct outputs for every name', () => {
  it('keeps letters of any script, and adds a stable hash where cleaning changed the name or two would collide', () => {
    const names = outputNames([
      '李明',
      '王芳',
      'Ana María',
      'ana_maría',
      'o\u0308zil',
      'özil',
      'Alice',
      'alice',
      'bob',
      '../x',
      'अमित',
    ]);
    expect([...names.values()]).toEqual([
      '李明',
      '王芳',
      `Ana_María-${nameHash('Ana María')}`,
      `ana_maría-${nameHash('ana_maría')}`,
      `özil-${nameHash('o\u0308zil')}`,
      `özil-${nameHash('özil')}`,
      `Alice-${nameHash('Alice')}`,
      `alice-${nameHash('alice')}`,
      'bob',
      `__x-${nameHash('../x')}`,
      'अमित',
    ]);
    expect(new Set([...names.values()].map((n) => n.toLowerCase())).size).toBe(names.size);
    // Stable: the same name gets the same file name in any class that does not make it collide, on any run.
    expect(outputNames(['Ana María']).get('Ana María')).toBe(names.get('Ana María'));
    expect(nameHash('李明')).toBe(nameHash('李明'));
    expect(cleanName('a/b c\u0000d😀')).toBe('a_b_c_d_');
  });

  it('refuses, before grading, two submissions that would still write under one name', () => {
    const klassA = join(klass, 'collide-a');
    const klassB = join(klass, 'collide-b');
    hand('collide-a/李明', good());
    hand('collide-b/王芳', good());
    expect(findSubmissionFolders([klassA, klassB], config).map((f) => f.split('/').pop())).toEqual(['李明', '王芳']);
    // A name that cleans, with its hash, to another's name as it stands.
    const clash = `x_y-${nameHash('x y')}`;
    hand(`collide-a/x y`, good());
    hand(`collide-b/${clash}`, good());
    expect(() => findSubmissionFolders([klassA, klassB], config)).toThrow(
      /would write their pictures and files under one name/,
    );
    expect(() => outputNames(['x y', clash])).toThrow(
      `the submissions "x y" and "${clash}" would write their pictures and files under one name (${clash}); rename one of the folders`,
    );
  });
});

function good(): Record<string, string> {
  return { 'phong.vert.glsl': VERTEX, 'phong.frag.glsl': 'void main() {}\n' };
}
