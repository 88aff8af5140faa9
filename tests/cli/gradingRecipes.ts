// The recipes of docs/grading.md, run as each system runs them, in temp folders that mimic each system's layout (the
// root in an environment variable), the files they write checked against each system's schema. Registered by
// courseRecipes.test.ts, in the packed course folder (courseFolder.globalSetup.ts); the install steps that download
// (GitHub's `npx playwright install`) are not run.
import { spawnSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, readFileSync, readdirSync, symlinkSync, writeFileSync } from 'node:fs';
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
  const block = [...docs.matchAll(/```(?:bash|yaml)\n([\s\S]*?)```/g)]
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
      const setup = bash(recipe('gradescope/setup.sh'), join(root, 'source'), { AUTOGRADER_ROOT: root });
      expect(setup.status, setup.stderr).toBe(0);
      expect(existsSync(join(root, 'source', 'node_modules', 'shading-viewports', 'dist', 'cli.js'))).toBe(true);
      const run = bash(recipe('gradescope/run_autograder'), root, { AUTOGRADER_ROOT: root });
      expect(run.status, run.stderr).toBe(0);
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
  });
}
