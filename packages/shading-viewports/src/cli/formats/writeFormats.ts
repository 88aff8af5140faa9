import { appendFileSync, mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import type { GradingResults, SubmissionResult } from '../gradingResults';
import { classroomBase64, githubClassroomRunners } from './githubClassroomResults';
import { gradescopeResults } from './gradescopeResults';
import type { FormatRequest } from './FormatRequest';
import { prairieLearnResults } from './prairieLearnResults';

function contents(
  format: FormatRequest['name'],
  submission: SubmissionResult,
  results: GradingResults,
  out: string,
): string {
  if (format === 'gradescope') return `${JSON.stringify(gradescopeResults(submission, results.scenes), null, 2)}\n`;
  if (format === 'prairielearn') return JSON.stringify(prairieLearnResults(submission, results.scenes, out));
  const runners = classroomBase64(githubClassroomRunners(submission, results.scenes));
  return `${JSON.stringify({ runners: Object.keys(runners).join(','), results: runners }, null, 2)}\n`;
}

/**
 * In a GitHub Actions step (GITHUB_OUTPUT set): the step output `runners` (the runners' names, joined by commas, for
 * the reporter's `runners` input) and one output of each runner's base64; with GITHUB_ENV set, each as the variable
 * `<NAME>_RESULTS` that the reporter reads, for the steps after this one.
 */
export function writeClassroomStep(runners: Record<string, string>): void {
  const output = process.env.GITHUB_OUTPUT;
  if (!output) return;
  appendFileSync(
    output,
    [`runners=${Object.keys(runners).join(',')}`, ...Object.entries(runners).map(([n, b]) => `${n}=${b}`), ''].join(
      '\n',
    ),
  );
  const env = process.env.GITHUB_ENV;
  if (env)
    appendFileSync(env, [...Object.entries(runners).map(([n, b]) => `${n.toUpperCase()}_RESULTS=${b}`), ''].join('\n'));
}

/**
 * Writes each requested system's file for each submission: at the format's `=<file>` (one submission graded), else
 * `<out>/<format>/<output name>.json`. GitHub Classroom's is `{ runners, results: { <runner>: <base64> } }`
 * (`githubClassroomRunners`), and in a workflow of one submission also its step outputs (`writeClassroomStep`).
 */
export function writeFormats(out: string, results: GradingResults, formats: readonly FormatRequest[]): void {
  for (const format of formats) {
    for (const submission of results.submissions) {
      const text = contents(format.name, submission, results, out);
      const file = format.file ?? join(out, format.name, `${submission.outputName}.json`);
      mkdirSync(dirname(file), { recursive: true });
      writeFileSync(file, text);
      if (format.name === 'github-classroom' && results.submissions.length === 1)
        writeClassroomStep((JSON.parse(text) as { results: Record<string, string> }).results);
    }
  }
}
