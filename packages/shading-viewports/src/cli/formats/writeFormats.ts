import { appendFileSync, mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import type { GradingResults, SubmissionResult } from '../gradingResults';
import { githubClassroomResults } from './githubClassroomResults';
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
  return Buffer.from(JSON.stringify(githubClassroomResults(submission, results.scenes))).toString('base64');
}

/**
 * Writes each requested system's file for each submission: at the format's `=<file>` (one submission graded), else
 * `<out>/<format>/<submission>.json` (`.b64` for GitHub Classroom, the base64 its reporter reads). For GitHub
 * Classroom in a workflow (GITHUB_OUTPUT set, one submission), also the step output `result=<base64>`.
 */
export function writeFormats(out: string, results: GradingResults, formats: readonly FormatRequest[]): void {
  for (const format of formats) {
    for (const submission of results.submissions) {
      const text = contents(format.name, submission, results, out);
      const file =
        format.file ??
        join(out, format.name, `${submission.outputName}.${format.name === 'github-classroom' ? 'b64' : 'json'}`);
      mkdirSync(dirname(file), { recursive: true });
      writeFileSync(file, text);
      if (format.name === 'github-classroom' && process.env.GITHUB_OUTPUT && results.submissions.length === 1)
        appendFileSync(process.env.GITHUB_OUTPUT, `result=${text}\n`);
    }
  }
}
