// The recipes of docs/grading.md, run as each system runs them, in temp folders that mimic each system's layout (the
// root in an environment variable), the files they write checked against each system's schema. Registered by
// courseRecipes.test.ts, in the packed course folder (courseFolder.globalSetup.ts); the install steps that download
// (GitHub's `npx playwright install`) are not run.
import { spawnSync } from 'node:child_process';
import {
  chmodSync,
  cpSync,
  existsSync,
  mkdirSync,
  readFileSync,
  readdirSync,
  symlinkSync,
  writeFileSync,
} from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import {
  githubClassroomProblems,
  gradescopeProblems,
  prairieLearnProblems,
  reporterNotice,
  reporterTable,
  type ReporterRunner,
} from './systemSchemas';

const docs = readFileSync(fileURLToPath(new URL('../../docs/grading.md', import.meta.url)), 'utf8');

/** The fenced block of docs/grading.md whose marker line is `# recipe: <name>`. */
function recipe(name: string): string {
  const block = [...docs.matchAll(/```(?:bash|yaml|dockerfile)\n([\s\S]*?)```/g)]
    .map((m) => m[1] as string)
    .find((text) => text.includes(`# recipe: ${name}\n`));
  if (!block) throw new Error(`docs/grading.md has no recipe ${name}`);
  return block;
}

/** The course's config cut to two scenes, the second hidden, with points and graded scoring: enough to see points, partial credit, a diagnosis and visibility. */
function recipeConfig(course: string): string {
  const config = JSON.parse(readFileSync(join(course, 'grading.json'), 'utf8')) as {
    scenes: Record<string, unknown>[];
    points?: unknown;
  };
  config.scenes = [config.scenes[1]!, { ...config.scenes[0]!, hidden: true }];
  config.points = { flat: 2, gouraud: 3, phong: 5 };
  (config as { scoring?: string }).scoring = 'graded';
  return JSON.stringify(config);
}

function bash(script: string, cwd: string, env: Record<string, string>) {
  const file = join(cwd, '.recipe.sh');
  writeFileSync(file, script);
  return spawnSync('bash', [file], { cwd, encoding: 'utf8', env: { ...process.env, ...env }, timeout: 300_000 });
}

/**
 * Stubs first on the PATH, each logging its call to `log`: `chromium` and `chromium-browser` as Ubuntu's snap wrappers
 * (print and exit 1), `curl` and `apt-get` (do nothing), and `npx`, whose `playwright install` stands for the download
 * (a link to Debian's Chromium where Playwright's own goes, under PLAYWRIGHT_BROWSERS_PATH) and which passes anything
 * else to the real npx.
 */
function stubs(dir: string): { env: Record<string, string>; log: string; browsers: string } {
  const bin = join(dir, 'stub-bin');
  mkdirSync(bin, { recursive: true });
  const log = join(dir, 'stub.log');
  writeFileSync(log, '');
  const browsers = join(dir, 'ms-playwright');
  const realNpx = spawnSync('sh', ['-c', 'command -v npx'], { encoding: 'utf8' }).stdout.trim();
  const write = (name: string, body: string) => {
    writeFileSync(join(bin, name), `#!/bin/sh\n${body}\n`);
    chmodSync(join(bin, name), 0o755);
  };
  for (const name of ['chromium', 'chromium-browser'])
    write(
      name,
      `echo "${name} $*" >> "${log}"\necho "Command '/usr/bin/${name}' requires the chromium snap to be installed." >&2\nexit 1`,
    );
  write('curl', `echo "curl $*" >> "${log}"\necho 'echo NodeSource set-up'`);
  write('apt-get', `echo "apt-get $*" >> "${log}"`);
  write(
    'npx',
    [
      'if [ "$1 $2 $3" = "--no-install playwright install" ]; then',
      `  echo "npx $*" >> "${log}"`,
      `  target=$(node -e "console.log(require('playwright').chromium.executablePath())")`,
      '  mkdir -p "$(dirname "$target")" && ln -sf /usr/bin/chromium "$target"',
      '  exit 0',
      'fi',
      `exec "${realNpx}" "$@"`,
    ].join('\n'),
  );
  return { env: { PATH: `${bin}:${process.env.PATH}`, PLAYWRIGHT_BROWSERS_PATH: browsers }, log, browsers };
}

/** Registers the recipes' tests; `course()` is the packed course folder (installed by courseFolder.globalSetup.ts). */
export function describeRecipes(course: () => string): void {
  describe("the recipes of docs/grading.md, run in each system's layout", () => {
    it("Gradescope: setup.sh installs the course, run_autograder writes results.json that fits Gradescope's schema", () => {
      const root = join(course(), 'gradescope-root');
      mkdirSync(join(root, 'source'), { recursive: true });
      for (const file of readdirSync(course()).filter((f) => f.endsWith('.tgz') || f.startsWith('package')))
        cpSync(join(course(), file), join(root, 'source', file));
      writeFileSync(join(root, 'source', 'grading.json'), recipeConfig(course()));
      cpSync(join(course(), 'submissions', 'own-es300-flipped-specular'), join(root, 'submission'), {
        recursive: true,
      });
      // Ubuntu as Gradescope's image has it: snap wrappers for chromium first on the PATH, an old Node (this
      // machine's 20), no browser download (the npx stub stands for Playwright's).
      const stubbed = stubs(root);
      const env = { AUTOGRADER_ROOT: root, ...stubbed.env };
      const setup = bash(recipe('gradescope/setup.sh'), join(root, 'source'), env);
      expect(setup.status, setup.stdout + setup.stderr).toBe(0);
      expect(existsSync(join(root, 'source', 'node_modules', 'shading-viewports', 'dist', 'cli.js'))).toBe(true);
      const calls = readFileSync(stubbed.log, 'utf8');
      expect(calls).toContain('curl -fsSL https://deb.nodesource.com/setup_22.x');
      expect(calls).toContain('apt-get install -y nodejs');
      expect(calls).toContain('npx --no-install playwright install --with-deps chromium');
      // doctor ends the set-up, every check ok, in Playwright's Chromium.
      expect(setup.stdout).toMatch(/^ok {5}Chromium .*ms-playwright.* with WebGL 2/m);
      expect(setup.stdout).not.toContain('FAILED');
      const run = bash(recipe('gradescope/run_autograder'), root, env);
      expect(run.status, run.stderr).toBe(0);
      expect(run.stdout).toContain(`grading 1 submission in ${stubbed.browsers}`);
      // The snap wrappers first on the PATH were never run.
      expect(
        readFileSync(stubbed.log, 'utf8')
          .split('\n')
          .filter((l) => /^chromium/.test(l)),
      ).toEqual([]);
      const results = JSON.parse(readFileSync(join(root, 'results', 'results.json'), 'utf8')) as {
        score: number;
        tests: { name: string; score: number; max_score: number; output: string; visibility: string }[];
      };
      expect(gradescopeProblems(results)).toEqual([]);
      expect(results.tests.reduce((sum, t) => sum + t.max_score, 0)).toBe(10);
      expect(results.score).toBeLessThan(10);
      expect(results.tests.filter((t) => t.visibility === 'after_due_date').map((t) => t.name)).toEqual([
        'flat: teapot, 301 x 257',
        'gouraud: teapot, 301 x 257',
        'phong: teapot, 301 x 257',
      ]);
      expect(results.tests.find((t) => t.name.startsWith('phong: teapot, orange'))!.output).toContain(
        'What differs from the correct shading: the highlight is missing.',
      );
    }, 600_000);

    it('PrairieLearn: the external grader writes /grade/results/results.json within its schema and 1 MB, with pictures', () => {
      const root = join(course(), 'grade-root');
      mkdirSync(join(root, 'tests'), { recursive: true });
      writeFileSync(join(root, 'tests', 'grading.json'), recipeConfig(course()));
      cpSync(join(course(), 'submissions', 'own-es300-flipped-specular'), join(root, 'student'), { recursive: true });
      const run = bash(recipe('prairielearn/grade.sh'), root, { GRADE_ROOT: root, SHADING_COURSE: course() });
      expect(run.status, run.stderr).toBe(0);
      const text = readFileSync(join(root, 'results', 'results.json'), 'utf8');
      expect(prairieLearnProblems(text)).toEqual([]);
      const results = JSON.parse(text) as { score: number; images: { label: string }[] };
      expect(results.score).toBeGreaterThan(0);
      expect(results.score).toBeLessThan(1);
      expect(results.images.map((i) => i.label)).toContain(
        'phong, teapot, orange light, CSS colours, turned, 299 x 298: your picture',
      );
    }, 600_000);

    it("GitHub Classroom: the workflow's grading step gives the reporter runners whose notice and table agree", () => {
      const workspace = join(course(), 'github-workspace');
      mkdirSync(join(workspace, '.github', 'grading'), { recursive: true });
      writeFileSync(join(workspace, '.github', 'grading', 'grading.json'), recipeConfig(course()));
      cpSync(join(course(), 'submissions', 'own-es300'), join(workspace, 'shaders'), { recursive: true });
      // The workflow's install step (npm ci) stands here for the course's installed folder.
      symlinkSync(join(course(), 'node_modules'), join(workspace, 'node_modules'));
      const workflow = recipe('github-classroom/classroom.yml');
      const step = /- name: Shading\n\s+id: shading\n\s+run: (.+)\n/.exec(workflow)?.[1];
      expect(step).toBeDefined();
      // The reporter's runners are the step's output; each runner's result reaches it as <NAME>_RESULTS.
      expect(workflow).toContain('runners: "${{ steps.shading.outputs.runners }}"');
      const output = join(workspace, 'github-output');
      const env = join(workspace, 'github-env');
      writeFileSync(output, '');
      writeFileSync(env, '');
      const run = bash(step!, workspace, { GITHUB_WORKSPACE: workspace, GITHUB_OUTPUT: output, GITHUB_ENV: env });
      expect(run.status, run.stderr).toBe(0);
      const names = (/^runners=(.+)$/m.exec(readFileSync(output, 'utf8'))?.[1] ?? '').split(',');
      const variables = Object.fromEntries(
        readFileSync(env, 'utf8')
          .split('\n')
          .filter(Boolean)
          .map((line) => [line.slice(0, line.indexOf('=')), line.slice(line.indexOf('=') + 1)]),
      );
      // As the reporter reads them: process.env[`${runner.toUpperCase()}_RESULTS`], base64 of JSON.
      const runners = names.map((name) => {
        const base64 = variables[`${name.toUpperCase()}_RESULTS`] ?? '';
        expect(githubClassroomProblems(base64), name).toEqual([]);
        return JSON.parse(Buffer.from(base64, 'base64').toString()) as ReporterRunner;
      });
      expect(names).toContain('phong1');
      expect(names).toContain('hidden');
      const notice = reporterNotice(runners);
      expect(notice.max).toBeCloseTo(10, 9);
      expect(notice.points).toBeCloseTo(10, 9);
      expect(reporterTable(runners).points).toBeCloseTo(notice.points, 9);
      // The hidden scene gives points only: no runner, test or message names it.
      expect(JSON.stringify(runners)).not.toContain('teapot, 301 x 257');
    }, 600_000);

    it('Gradescope: with no browser, run_autograder ends within 30 s and results.json says not graded (BROWSER_UNAVAILABLE)', () => {
      // The layout the first Gradescope test set up and installed.
      const root = join(course(), 'gradescope-root');
      const started = performance.now();
      const run = bash(recipe('gradescope/run_autograder'), root, {
        AUTOGRADER_ROOT: root,
        CHROMIUM_PATH: join(root, 'no-chromium'),
      });
      expect((performance.now() - started) / 1000).toBeLessThan(30);
      expect(run.status, run.stderr).toBe(0);
      const results = JSON.parse(readFileSync(join(root, 'results', 'results.json'), 'utf8')) as { output: string };
      expect(gradescopeProblems(results)).toEqual([]);
      expect(results.output).toMatch(/^Not graded: the autograder could not run \(BROWSER_UNAVAILABLE: /);
    }, 120_000);

    it('Gradescope: when the CLI fails before it writes anything, run_autograder writes the fallback results.json', () => {
      const root = join(course(), 'gradescope-root');
      const bin = join(root, 'failing-bin');
      mkdirSync(bin, { recursive: true });
      writeFileSync(join(bin, 'npx'), '#!/bin/sh\nexit 9\n');
      chmodSync(join(bin, 'npx'), 0o755);
      const run = bash(recipe('gradescope/run_autograder'), root, {
        AUTOGRADER_ROOT: root,
        PATH: `${bin}:${process.env.PATH}`,
      });
      expect(run.status, run.stderr).toBe(0);
      const results = JSON.parse(readFileSync(join(root, 'results', 'results.json'), 'utf8')) as { output: string };
      expect(gradescopeProblems(results)).toEqual([]);
      expect(results.output).toBe(
        'Not graded: the autograder failed (exit 9) before it wrote the results. This is not your score; the course staff will grade this submission again.',
      );
    });

    it('PrairieLearn: with no browser, grade.sh ends within 30 s with gradable: false (BROWSER_UNAVAILABLE)', () => {
      const root = join(course(), 'grade-root');
      const started = performance.now();
      const run = bash(recipe('prairielearn/grade.sh'), root, {
        GRADE_ROOT: root,
        SHADING_COURSE: course(),
        CHROMIUM_PATH: join(root, 'no-chromium'),
      });
      expect((performance.now() - started) / 1000).toBeLessThan(30);
      expect(run.status, run.stderr).toBe(0);
      const text = readFileSync(join(root, 'results', 'results.json'), 'utf8');
      expect(prairieLearnProblems(text)).toEqual([]);
      const results = JSON.parse(text) as { gradable: boolean; message: string };
      expect(results.gradable).toBe(false);
      expect(results.message).toContain('BROWSER_UNAVAILABLE');
    }, 120_000);

    it("PrairieLearn: the Dockerfile builds on Node 22 or newer with Playwright's Chromium, and runs doctor", () => {
      // Docker is not run here: the image's lines are read.
      const dockerfile = recipe('prairielearn/Dockerfile');
      expect(Number(/^FROM node:(\d+)-/m.exec(dockerfile)?.[1])).toBeGreaterThanOrEqual(22);
      expect(dockerfile).toMatch(/^WORKDIR \/course$/m);
      expect(dockerfile).toMatch(/^RUN npm ci .*&& npx --no-install playwright install --with-deps chromium/m);
      expect(dockerfile).toMatch(/^RUN npx --no-install shading-viewports doctor$/m);
    });

    it("GitHub Classroom: the workflow runs on push and repository_dispatch, as Classroom's own, on Node 22", () => {
      const workflow = recipe('github-classroom/classroom.yml');
      expect(workflow).toMatch(/^on: \[push, repository_dispatch\]$/m);
      expect(workflow).toContain('with: { node-version: 22 }');
    });
  });
}
