import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import type { ShadingModel } from '../../models/shadingModels';
import type { GradingConfig } from '../../grading/checkGradingConfig';
import type { GraderFault } from '../GraderFault';
import { scenePoints } from '../scenePoints';
import type { FormatRequest } from './FormatRequest';
import { writeClassroomStep } from './writeFormats';

const escapeXml = (text: string) => text.replace(/[<>&"']/g, (c) => `&#${c.charCodeAt(0)};`);

/** The sentence every file gives: not graded, why, and what the staff does about it. */
function sentence(fault: GraderFault): string {
  return `Not graded: the autograder could not run (${fault.code}: ${fault.message}). This is not your score; the course staff will grade this submission again. For the staff: ${fault.fix}.`;
}

/** The file each system reads for one submission the grader could not grade, in that system's own terms for it. */
function contents(format: FormatRequest['name'], fault: GraderFault, maxScore: number): string {
  const text = sentence(fault);
  if (format === 'prairielearn')
    // PrairieLearn's own "could not grade": the attempt is not counted and no score is recorded.
    return JSON.stringify({ gradable: false, score: 0, message: text, tests: [], images: [] });
  if (format === 'github-classroom') {
    // The reporter's "error" status, the one a runner that could not run reports: one runner, `grader`, in the file
    // of githubClassroomRunners' shape.
    const grader = Buffer.from(
      JSON.stringify({
        version: 1,
        status: 'error',
        max_score: maxScore,
        tests: [
          {
            name: `the grader could not run (${fault.code})`,
            status: 'error',
            score: 0,
            message: text,
            test_code: 'shading-viewports grade',
            filename: '',
            line_no: 0,
            duration: 0,
          },
        ],
      }),
    ).toString('base64');
    return `${JSON.stringify({ runners: 'grader', results: { grader } }, null, 2)}\n`;
  }
  // Gradescope has no "not graded" field: its score is required, so the output says first that it is not a grade, no
  // test is shown as failed, and extra_data carries the code for the staff's regrade.
  return `${JSON.stringify(
    {
      score: 0,
      output: text,
      output_format: 'text',
      visibility: 'visible',
      stdout_visibility: 'hidden',
      tests: [],
      extra_data: { graderFault: { code: fault.code, message: fault.message, fix: fault.fix } },
    },
    null,
    2,
  )}\n`;
}

/**
 * What a run the grader could not finish leaves behind: results.json with the fault and no submission, junit.xml with
 * one `<error>` of the fault's code, report.html with its sentence, and for each `--format` each submission's file
 * saying it was not graded (never a zero that reads as a grade).
 */
export function writeFaultOutputs(
  out: string,
  fault: GraderFault,
  config: GradingConfig,
  /** Each submission's output name (`outputNames`), for the files of `--format`s without `=<file>`. */
  names: readonly string[],
  formats: readonly FormatRequest[],
): void {
  const record = { code: fault.code, message: fault.message, fix: fault.fix };
  mkdirSync(out, { recursive: true });
  writeFileSync(
    join(out, 'results.json'),
    `${JSON.stringify({ passed: false, fault: record, scenes: [], shard: null, submissions: [] }, null, 2)}\n`,
  );
  writeFileSync(
    join(out, 'junit.xml'),
    `<?xml version="1.0" encoding="UTF-8"?>\n<testsuites name="shading-viewports grade" tests="1" failures="0" errors="1">\n  <testsuite name="shading-viewports grade" tests="1" failures="0" errors="1">\n    <testcase classname="shading-viewports" name="grader">\n      <error type="${fault.code}" message="${escapeXml(fault.message)}">${escapeXml(sentence(fault))}</error>\n    </testcase>\n  </testsuite>\n</testsuites>\n`,
  );
  writeFileSync(
    join(out, 'report.html'),
    `<!doctype html>\n<html lang="en"><head><meta charset="utf-8"><title>shading-viewports: not graded</title></head>\n<body><h1>Not graded: ${fault.code}</h1><p>${escapeXml(fault.message)}</p><p>Fix: ${escapeXml(fault.fix)}.</p></body></html>\n`,
  );
  const models = Object.keys(config.models) as ShadingModel[];
  const maxScore = models.reduce(
    (sum, model) => sum + config.scenes.reduce((total, _, i) => total + scenePoints(config, i, model), 0),
    0,
  );
  for (const format of formats) {
    const text = contents(format.name, fault, maxScore);
    const files = format.file ? [format.file] : names.map((name) => join(out, format.name, `${name}.json`));
    for (const file of files) {
      mkdirSync(dirname(file), { recursive: true });
      writeFileSync(file, text);
    }
    if (format.name === 'github-classroom' && names.length <= 1)
      writeClassroomStep((JSON.parse(text) as { results: Record<string, string> }).results);
  }
}
