import { parseArgs } from 'node:util';
import { grade } from './grade';
import { UsageError } from './gradingConfig';
import { mergeResults } from './mergeResults';
import { doctor } from './doctor';
import { GraderFault } from './GraderFault';

const GRADE = `  shading-viewports grade <submission folders…> --config <grading.json> --out <dir> [--shard i/n] [--jobs N]
                         [--format gradescope|prairielearn|github-classroom[=<file>]]…

grade   renders each submission's programs through <shading-viewports> in headless Chromium and compares them with the
        reference renderer, scene by scene; writes results.json, report.html, junit.xml and pictures/ into --out.
        A folder argument is one submission, or a folder of submission folders. --jobs N grades N at once;
        --format writes each system's own file too (=<file> for a run of one submission).`;
const MERGE = `  shading-viewports merge <shard --out folders…> --out <dir>

merge   joins the --out folders of the shards of one class into one results.json, report.html and junit.xml.`;
const DOCTOR = `  shading-viewports doctor

doctor  checks what grading needs on this machine: Node's version, Playwright, a Chromium that starts with WebGL 2
        (and what renders it), and a one-scene grade of the built-in programs against the reference; prints each
        check ok or failed with its fix, and exits 1 when one failed.`;
const FOOTER = `Exit code: 0 when every submission passed, 1 when one did not, 2 for a usage or config error, 3 when the grader
could not run (BROWSER_UNAVAILABLE, PLAYWRIGHT_MISSING, PAGE_CRASHED, PAGE_UNRESPONSIVE; each --format file says so).
Chromium: CHROMIUM_PATH, else Playwright's own, else /usr/bin/chromium. See docs/grading.md.`;
const HELP = `Usage:\n${GRADE}\n\n${MERGE}\n\n${DOCTOR}\n\n${FOOTER}`;
const USAGE: Record<string, string> = {
  grade: `Usage:\n${GRADE}\n\n${FOOTER}`,
  merge: `Usage:\n${MERGE}`,
  doctor: `Usage:\n${DOCTOR}`,
};

/** Runs the CLI with `argv` (the arguments after the program name); resolves to the exit code. */
export async function main(argv: readonly string[]): Promise<number> {
  const [command, ...rest] = argv;
  try {
    if (command === undefined || command === '--help' || command === '-h' || command === 'help') {
      console.log(HELP);
      return command === undefined ? 2 : 0;
    }
    const usage = USAGE[command];
    if (usage && (rest.includes('--help') || rest.includes('-h'))) {
      console.log(usage);
      return 0;
    }
    if (command === 'doctor') {
      if (rest.length > 0) throw new UsageError('doctor takes no arguments (shading-viewports doctor --help)');
      return (await doctor()) ? 0 : 1;
    }
    const { values, positionals } = parseArgs({
      args: [...rest],
      allowPositionals: true,
      options: {
        config: { type: 'string' },
        out: { type: 'string' },
        shard: { type: 'string' },
        jobs: { type: 'string' },
        format: { type: 'string', multiple: true },
      },
    });
    if (!values.out) throw new UsageError(`${command} needs --out <dir>`);
    if (command === 'grade') {
      if (!values.config) throw new UsageError('grade needs --config <grading.json>');
      if (positionals.length === 0)
        throw new UsageError('grade needs at least one submission folder (or a folder of them)');
      const jobs = values.jobs === undefined ? 1 : Number(values.jobs);
      const results = await grade({
        folders: positionals,
        config: values.config,
        out: values.out,
        jobs,
        formats: values.format ?? [],
        ...(values.shard ? { shard: values.shard } : {}),
      });
      return results.passed ? 0 : 1;
    }
    if (command === 'merge') {
      if (values.config || values.shard || values.jobs || values.format)
        throw new UsageError("merge takes only the shards' folders and --out");
      const merged = mergeResults(positionals, values.out);
      const passed = merged.submissions.filter((s) => s.passed).length;
      console.log(
        `${passed} of ${merged.submissions.length} submissions passed (merged from ${positionals.length} shards) → ${values.out}`,
      );
      return merged.passed ? 0 : 1;
    }
    throw new UsageError(`unknown command "${command}"; use grade, merge or doctor (shading-viewports --help)`);
  } catch (error) {
    if (error instanceof GraderFault) {
      console.error(`shading-viewports: ${error.code}: ${error.message}\n  fix: ${error.fix}`);
      return 3;
    }
    if (error instanceof UsageError || (error as { code?: string }).code === 'ERR_PARSE_ARGS_UNKNOWN_OPTION') {
      console.error(`shading-viewports: ${(error as Error).message}`);
      return 2;
    }
    throw error;
  }
}
