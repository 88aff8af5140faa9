import type { SubmissionResult } from '../gradingResults';
import { submissionTests, testTotals, type TestScene } from './submissionTests';

/**
 * One submission as Gradescope reads `/autograder/results/results.json`: `score`, `output`, `visibility`,
 * `stdout_visibility` and `tests[]` with `name`, `score`, `max_score`, `status`, `output`, `output_format` and
 * `visibility`. A hidden scene's tests are `after_due_date` on every path (errors too), and the top output counts the
 * visible tests only. The tests' `max_score` sum to the config's total, and `score` is the sum of theirs, the number
 * the output says.
 */
export function gradescopeResults(submission: SubmissionResult, scenes: readonly TestScene[]): Record<string, unknown> {
  const tests = submissionTests(submission, scenes);
  const { score, maxScore } = testTotals(tests);
  const visible = tests.filter((t) => !t.hidden);
  const hidden = tests.length - visible.length;
  return {
    score,
    output: `${visible.filter((t) => t.status === 'pass').length} of ${visible.length} visible tests passed${hidden > 0 ? ` (${hidden} more are shown after the due date)` : ''}; points ${score} of ${maxScore}.`,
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
