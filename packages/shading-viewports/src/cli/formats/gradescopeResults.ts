import type { SubmissionResult } from '../gradingResults';
import { submissionTests } from './submissionTests';

/**
 * One submission as Gradescope reads `/autograder/results/results.json`: `score`, `output`, `visibility`,
 * `stdout_visibility` and `tests[]` with `name`, `score`, `max_score`, `status`, `output`, `output_format` and
 * `visibility` (a hidden scene: `after_due_date`, still scored).
 */
export function gradescopeResults(
  submission: SubmissionResult,
  scenes: readonly { name: string }[],
): Record<string, unknown> {
  const tests = submissionTests(submission, scenes);
  return {
    score: Math.round(submission.score * 1000) / 1000,
    output: `${tests.filter((t) => t.status === 'pass').length} of ${tests.length} tests passed (points ${Math.round(submission.score * 100) / 100} of ${submission.maxScore}).`,
    output_format: 'text',
    visibility: 'visible',
    stdout_visibility: 'hidden',
    tests: tests.map((t) => ({
      name: t.name,
      score: t.points,
      max_score: t.maxPoints,
      status: t.status === 'pass' ? 'passed' : 'failed',
      output: t.output,
      output_format: 'text',
      visibility: t.hidden ? 'after_due_date' : 'visible',
    })),
  };
}
