import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { SubmissionResult } from '../gradingResults';
import { submissionTests } from './submissionTests';

/** PrairieLearn refuses a results file over 1 MB; the pictures stop short of it. */
const PRAIRIELEARN_LIMIT = 1_000_000;

/**
 * One submission as PrairieLearn's external grader reads `/grade/results/results.json`: `gradable`, `score` from 0 to
 * 1, `message`, `tests[]` with `name`, `points`, `max_points`, `message` and `output`, and `images[]` of
 * `{ label, url }` (data URIs of the failing scenes' pictures, the student's, the reference, the difference and the
 * mistake's), as many as fit in 1 MB with the rest. A hidden scene keeps its points, not its output.
 */
export function prairieLearnResults(
  submission: SubmissionResult,
  scenes: readonly { name: string }[],
  folder: string,
): Record<string, unknown> {
  const tests = submissionTests(submission, scenes);
  const images: { label: string; url: string }[] = [];
  const result = {
    gradable: true,
    score: submission.maxScore > 0 ? Math.min(1, submission.score / submission.maxScore) : 0,
    message: '',
    tests: tests.map((t) => ({
      name: t.name,
      points: t.points,
      max_points: t.maxPoints,
      message: t.hidden ? 'hidden until after the due date (graded)' : (t.output.split('\n')[0] ?? ''),
      output: t.hidden ? '' : t.output,
    })),
    images,
  };
  let size = Buffer.byteLength(JSON.stringify(result));
  const pictures = tests.filter((t) => !t.hidden).flatMap((t) => t.pictures);
  let left = 0;
  for (const picture of pictures) {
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
  result.message = `${tests.filter((t) => t.status === 'pass').length} of ${tests.length} tests passed.${left > 0 ? ` ${left} pictures left out to keep the results within PrairieLearn's 1 MB; report.html has them all.` : ''}`;
  return result;
}
