// Proves that the built CLI never hangs when the grader itself cannot run: a CHROMIUM_PATH that does not exist, a
// snap-style stub that prints and exits, a stub that never answers, no Playwright, a page that crashes and a page that
// never answers each end the process within 30 s with exit code 3, the fault's code and its fix, nothing of the
// browser left running, and each --format file (Gradescope, PrairieLearn, GitHub Classroom, junit.xml) saying the
// submission was not graded in that system's terms, never as a grade. Also `grade --help` and `doctor --help`, and
// doctor on this machine and with a stub. The stubs are shell scripts; the crashing and silent pages are the real
// Chromium with a renderer wrapper that exits or sleeps. It does not grade a class (courseFolder.test.ts does).
import { spawnSync } from 'node:child_process';
import {
  chmodSync,
  cpSync,
  existsSync,
  mkdirSync,
  mkdtempSync,
  readFileSync,
  rmSync,
  symlinkSync,
  writeFileSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { githubClassroomProblems, gradescopeProblems, prairieLearnProblems } from './systemSchemas';

const dist = fileURLToPath(new URL('../../packages/shading-viewports/dist/', import.meta.url));
const own = fileURLToPath(new URL('../fixtures/submissions/own-es300/', import.meta.url));
const fixtureConfig = fileURLToPath(new URL('../fixtures/submissions/grading.config.json', import.meta.url));
const root = fileURLToPath(new URL('../../', import.meta.url));
let dir = '';
/** A marker in every stub's command line, to find what is left running. */
const MARK = `sv-fault-${process.pid}`;

function script(name: string, body: string): string {
  const file = join(dir, name);
  writeFileSync(file, `#!/bin/sh\n# ${MARK}\n${body}\n`);
  chmodSync(file, 0o755);
  return file;
}

/** Runs the built CLI with `env` over this process's, from `cwd`: exit code, output, seconds. */
function cli(args: string[], env: Record<string, string> = {}, cwd = root, entry = join(dist, 'cli.js')) {
  const started = performance.now();
  const run = spawnSync('node', [entry, ...args], {
    cwd,
    encoding: 'utf8',
    env: { ...process.env, ...env },
    timeout: 90_000,
  });
  return { code: run.status, stdout: run.stdout, stderr: run.stderr, seconds: (performance.now() - started) / 1000 };
}

/** Processes still running with MARK in their command line (a stub's, or a renderer wrapper's). */
function leftRunning(): string[] {
  const run = spawnSync('pgrep', ['-af', MARK], { encoding: 'utf8' });
  return run.stdout
    .split('\n')
    .filter((line) => line && !line.includes('pgrep'))
    .map((line) => line.slice(0, 120));
}

/** `grade` of one submission with every format, into `out`. */
function gradeOne(out: string, env: Record<string, string>, cwd = root, entry?: string) {
  const args = ['grade', own, '--config', join(dir, 'grading.json'), '--out', join(dir, out)];
  for (const format of ['gradescope', 'prairielearn', 'github-classroom']) args.push('--format', format);
  return cli(args, env, cwd, entry);
}

/** Each system's file of a run the grader could not run: read, checked against the schema, and not a grade. */
function expectNotGraded(out: string, code: string) {
  const at = (file: string) => readFileSync(join(dir, out, file), 'utf8');
  const gradescope = JSON.parse(at('gradescope/own-es300.json')) as {
    output: string;
    tests: unknown[];
    extra_data: { graderFault: { code: string } };
  };
  expect(gradescopeProblems(gradescope)).toEqual([]);
  expect(gradescope.output).toMatch(new RegExp(`^Not graded: the autograder could not run \\(${code}: `));
  expect(gradescope.output).toContain('This is not your score');
  expect(gradescope.tests).toEqual([]);
  expect(gradescope.extra_data.graderFault.code).toBe(code);
  const prairielearn = at('prairielearn/own-es300.json');
  expect(prairieLearnProblems(prairielearn)).toEqual([]);
  const pl = JSON.parse(prairielearn) as { gradable: boolean; message: string };
  expect(pl.gradable).toBe(false);
  expect(pl.message).toContain(code);
  const runners = JSON.parse(at('github-classroom/own-es300.json')) as {
    runners: string;
    results: Record<string, string>;
  };
  expect(runners.runners).toBe('grader');
  const classroom = runners.results.grader!;
  expect(githubClassroomProblems(classroom)).toEqual([]);
  const gh = JSON.parse(Buffer.from(classroom, 'base64').toString()) as {
    status: string;
    max_score: number;
    tests: { status: string; message: string }[];
  };
  expect(gh.status).toBe('error');
  expect(gh.max_score).toBe(3);
  expect(gh.tests.map((t) => t.status)).toEqual(['error']);
  expect(gh.tests[0]!.message).toContain(code);
  const junit = at('junit.xml');
  expect(junit).toContain('failures="0" errors="1"');
  expect(junit).toContain(`<error type="${code}"`);
  const results = JSON.parse(at('results.json')) as { passed: boolean; fault: { code: string }; submissions: [] };
  expect(results.passed).toBe(false);
  expect(results.fault.code).toBe(code);
  expect(results.submissions).toEqual([]);
}

beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'grader-faults-'));
  const config = JSON.parse(readFileSync(fixtureConfig, 'utf8')) as { scenes: unknown[] };
  writeFileSync(join(dir, 'grading.json'), JSON.stringify({ ...config, scenes: config.scenes.slice(0, 1) }));
});
afterAll(() => {
  for (const line of leftRunning()) spawnSync('kill', ['-9', line.split(' ')[0]!]);
  if (dir) rmSync(dir, { recursive: true, force: true });
});

describe('the grader that cannot run answers within 30 s, with a code, its fix and each system’s file', () => {
  it('a CHROMIUM_PATH that does not exist is BROWSER_UNAVAILABLE', () => {
    const run = gradeOne('missing', { CHROMIUM_PATH: join(dir, 'no-such-chromium') });
    expect(run.code, run.stderr).toBe(3);
    expect(run.seconds).toBeLessThan(30);
    expect(run.stderr).toContain(`BROWSER_UNAVAILABLE: CHROMIUM_PATH is ${join(dir, 'no-such-chromium')}`);
    expect(run.stderr).toMatch(/fix: point CHROMIUM_PATH at a Chromium that runs here/);
    expectNotGraded('missing', 'BROWSER_UNAVAILABLE');
  });

  it('merge refuses a shard the grader could not run, rather than lose its students', () => {
    const run = cli(['merge', join(dir, 'missing'), '--out', join(dir, 'merged')]);
    expect(run.code).toBe(2);
    expect(run.stderr).toContain(
      `${join(dir, 'missing')} was not graded (BROWSER_UNAVAILABLE: CHROMIUM_PATH is ${join(dir, 'no-such-chromium')}, which does not exist); grade that shard again, then merge`,
    );
  });

  it('a snap-style stub that prints and exits is BROWSER_UNAVAILABLE, with what it printed and the snap fix', () => {
    const stub = script(
      'chromium-snap',
      `echo "Command '/usr/bin/chromium-browser' requires the chromium snap to be installed." >&2\nexit 1`,
    );
    const run = gradeOne('snap', { CHROMIUM_PATH: stub });
    expect(run.code, run.stderr).toBe(3);
    expect(run.seconds).toBeLessThan(30);
    expect(run.stderr).toContain('requires the chromium snap to be installed');
    expect(run.stderr).toContain(
      'fix: this Chromium is a snap wrapper, which does not run in a container: run npx playwright install --with-deps chromium and unset CHROMIUM_PATH',
    );
    expectNotGraded('snap', 'BROWSER_UNAVAILABLE');
  });

  it('a stub that never answers is BROWSER_UNAVAILABLE within 30 s, and nothing of it is left running', () => {
    const stub = script('chromium-silent', 'sleep 300');
    const run = gradeOne('silent', { CHROMIUM_PATH: stub });
    expect(run.code, run.stderr).toBe(3);
    expect(run.seconds).toBeLessThan(30);
    expect(run.stderr).toMatch(
      /BROWSER_UNAVAILABLE: Chromium \(.*chromium-silent, CHROMIUM_PATH\) did not start within 15 s/,
    );
    expect(run.stderr).not.toContain('resources left open');
    expect(leftRunning()).toEqual([]);
    expectNotGraded('silent', 'BROWSER_UNAVAILABLE');
  }, 90_000);

  it('a page that crashes as it opens is PAGE_CRASHED, or PAGE_UNRESPONSIVE when Playwright never hears of the crash', () => {
    // A renderer that dies at once: Playwright reports "Target crashed" at times, and at others its new page never
    // resolves; both are a grader fault within the page's 15 s.
    const wrapper = script('renderer-crashes', 'exit 3');
    const stub = script('chromium-crashing', `exec /usr/bin/chromium --renderer-cmd-prefix=${wrapper} "$@"`);
    const run = gradeOne('crashed', { CHROMIUM_PATH: stub });
    expect(run.code, run.stderr).toBe(3);
    expect(run.seconds).toBeLessThan(30);
    const code = /(PAGE_CRASHED|PAGE_UNRESPONSIVE): the grading page (crashed|did not open)/.exec(run.stderr)?.[1];
    expect(code, run.stderr).toBeDefined();
    expect(leftRunning()).toEqual([]);
    expectNotGraded('crashed', code!);
  }, 90_000);

  it('a page that never answers is PAGE_UNRESPONSIVE', () => {
    const wrapper = script('renderer-sleeps', 'sleep 300');
    const stub = script('chromium-stuck', `exec /usr/bin/chromium --renderer-cmd-prefix=${wrapper} "$@"`);
    const run = gradeOne('stuck', { CHROMIUM_PATH: stub });
    expect(run.code, run.stderr).toBe(3);
    expect(run.seconds).toBeLessThan(30);
    expect(run.stderr).toContain('PAGE_UNRESPONSIVE: the grading page did not open within 15 s');
    expect(run.stderr).not.toContain('resources left open');
    expect(leftRunning()).toEqual([]);
    expectNotGraded('stuck', 'PAGE_UNRESPONSIVE');
  }, 90_000);

  it('no Playwright is PLAYWRIGHT_MISSING, with the install command', () => {
    // The command alone, with three beside it and no Playwright anywhere above it.
    const alone = join(dir, 'alone');
    mkdirSync(join(alone, 'node_modules'), { recursive: true });
    for (const file of ['cli.js', 'node', 'shading-viewports.standalone.js'])
      cpSync(join(dist, file), join(alone, 'dist', file), { recursive: true });
    symlinkSync(join(root, 'node_modules', 'three'), join(alone, 'node_modules', 'three'));
    writeFileSync(join(alone, 'package.json'), '{ "type": "module" }');
    const run = gradeOne('no-playwright', {}, alone, join(alone, 'dist', 'cli.js'));
    expect(run.code, run.stderr).toBe(3);
    expect(run.seconds).toBeLessThan(30);
    expect(run.stderr).toContain('PLAYWRIGHT_MISSING: Playwright is not installed');
    expect(run.stderr).toContain("fix: run npm install --save-dev playwright in the course's folder");
    expectNotGraded('no-playwright', 'PLAYWRIGHT_MISSING');
  });
});

describe('--help and doctor', () => {
  it('grade --help and doctor --help print their usage and exit 0', () => {
    const grade = cli(['grade', '--help']);
    expect(grade.code, grade.stderr).toBe(0);
    expect(grade.stdout).toMatch(/^Usage:\n {2}shading-viewports grade <submission folders…> --config/);
    const doctor = cli(['doctor', '--help']);
    expect(doctor.code, doctor.stderr).toBe(0);
    expect(doctor.stdout).toMatch(/^Usage:\n {2}shading-viewports doctor\n/);
  });

  it('doctor says ok for each check on this machine and exits 0', () => {
    const run = cli(['doctor']);
    console.log(run.stdout);
    expect(run.code, run.stdout + run.stderr).toBe(0);
    const lines = run.stdout.trim().split('\n');
    expect(lines.map((l) => l.split(' ')[0])).toEqual(['ok', 'ok', 'ok', 'ok']);
    expect(lines[0]).toMatch(/^ok {5}Node \d+\.\d+\.\d+/);
    expect(lines[1]).toMatch(/^ok {5}playwright \d+\.\d+\.\d+/);
    expect(lines[2]).toMatch(/with WebGL 2 on SwiftShader, on the CPU: ANGLE/);
    expect(lines[3]).toMatch(/one-scene grade .*: flat pass .*, gouraud pass .*, phong pass /);
  }, 90_000);

  it('doctor with a stub for Chromium says FAILED with the fix and exits 1 within 30 s', () => {
    const stub = script('chromium-doctor', 'echo "no display" >&2\nexit 1');
    const run = cli(['doctor'], { CHROMIUM_PATH: stub });
    expect(run.code).toBe(1);
    expect(run.seconds).toBeLessThan(30);
    expect(run.stdout).toMatch(
      /^FAILED BROWSER_UNAVAILABLE: Chromium \(.*chromium-doctor, CHROMIUM_PATH\) did not start/m,
    );
    expect(run.stdout).toMatch(
      /\n {7}fix: run .*chromium-doctor --headless --version by hand to see why, or use Playwright's own: npx playwright install --with-deps chromium/,
    );
    expect(existsSync(stub)).toBe(true);
  });
});
