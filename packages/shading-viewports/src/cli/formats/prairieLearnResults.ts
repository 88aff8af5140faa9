import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { SubmissionResult } from '../gradingResults';
import { hundredths } from './largestRemainder';
import { submissionTests, testTotals, type TestScene } from './submissionTests';

/** PrairieLearn refuses a results file over 1 MB; the pictures stop short of it. */
const PRAIRIELEARN_LIMIT = 1_000_000;

/**
 * One submission as PrairieLearn's external grader reads `/grade/results/results.json`: `gradable`, `score` from 0 to
 * 1, `message`, `tests[]` with `name`, `points`, `max_points`, `message` and `output`, and `images[]` of
 * `{ label, url }` (data URIs of the failing visible scenes' pictures, the student's, the reference, the difference and
 * the mistake's), as many as fit in 1 MB with the rest. The hidden scenes are one test of their points only, named by
 * no scene; the tests' `max_points` sum to the config's total, and `score` is their points over it.
 */
export function prairieLearnResults(
  submission: SubmissionResult,
  scenes: readonly TestScene[],
  folder: string,
): Record<string, unknown> {
  const all = submissionTests(submission, scenes);
  const { score, maxScore } = testTotals(all);
  const visible = all.filter((t) => !t.hidden);
  const hidden = all.filter((t) => t.hidden);
  const images: { label: string; url: string }[] = [];
  const tests = visible.map((t) => ({
    name: t.name,
    points: t.points,
    max_points: t.maxPoints,
    message: t.output.split('\n')[0] ?? '',
    output: t.output,
  }));
  if (hidden.length > 0)
    tests.push({
      name: 'hidden scenes',
      points: hundredths(hidden.reduce((sum, t) => sum + t.points, 0)),
      max_points: hundredths(hidden.reduce((sum, t) => sum + t.maxPoints, 0)),
      message: `${hidden.length} tests are hidden until after the due date; their points count in the score`,
      output: '',
    });
  // A program that does not compile is not graded (PrairieLearn's documented answer to a syntax error): the student
  // reads the compiler's message and the attempt is not counted.
  const notCompiled = Object.entries(submission.models).filter(([, m]) => m.error?.code === 'SHADER_COMPILE');
  const result = {
    gradable: notCompiled.length === 0,
    score: maxScore > 0 ? Math.min(1, score / maxScore) : 0,
    message: '',
    tests,
    images,
  };
  let size = Buffer.byteLength(JSON.stringify(result));
  let left = 0;
  for (const picture of visible.flatMap((t) => t.pictures)) {
    const path = join(folder, picture.file);
    if (!existsSync(path)) continue;
    const image = { label: picture.label, url: `data:image/png;base64,${readFileSync(path).toString('base64')}` };
    const more = Buffer.byteLength(JSON.stringify(image)) + 1;
    // Room kept for the sentence that says how many were left out.
    if (size + more > PRAIRIELEARN_LIMIT - 200) {
      left++;
      continue;
    }
    images.push(image);
    size += more;
  }
  result.message = `${notCompiled.length > 0 ? `Not graded: ${notCompiled.map(([model]) => model).join(', ')} did not compile (the tests say where); fix it and submit again, this attempt does not count. ` : ''}${visible.filter((t) => t.status === 'pass').length} of ${visible.length} visible tests passed; points ${score} of ${maxScore}.${left > 0 ? ` ${left} pictures left out to keep the results within PrairieLearn's 1 MB; report.html has them all.` : ''}`;
  return result;
}
