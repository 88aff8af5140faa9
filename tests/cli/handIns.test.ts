// Proves that what students really hand in becomes a coded error with a sentence for that submission, never a crash
// nor a file's text in the results: links and #includes reaching outside the folder, a bindings.json linked to a
// system file, a huge file, bytes that are not UTF-8, an empty folder; and that an #include of the student's own file
// is put in its place. It reads folders only (the endless loop is tests/cli/courseFolder.test.ts's, in Chromium).
import { mkdirSync, mkdtempSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { checkGradingConfig } from '../../packages/shading-viewports/src/cli/gradingConfig';
import { findSubmissionFolders, readSubmission } from '../../packages/shading-viewports/src/cli/submissions';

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
