import type { SubmissionResult } from '../gradingResults';
import { submissionTests } from './submissionTests';

/**
 * One submission as GitHub Classroom's autograding reporter reads a runner's result (before its base64):
 * `{ version: 1, status, max_score, tests: [{ name, status, score, message, … }] }`. A hidden scene keeps its score
 * and says only that it is hidden (the reporter shows every message).
 */
export function githubClassroomResults(
  submission: SubmissionResult,
  scenes: readonly { name: string }[],
): Record<string, unknown> {
  const tests = submissionTests(submission, scenes);
  return {
    version: 1,
    status: tests.some((t) => t.status === 'error')
      ? 'error'
      : tests.every((t) => t.status === 'pass')
        ? 'pass'
        : 'fail',
    max_score: submission.maxScore,
    tests: tests.map((t) => ({
      name: t.name,
      status: t.status,
      score: t.points,
      message: t.hidden ? 'This scene is hidden until after the due date; it is graded.' : t.output,
      test_code: `shading-viewports grade (${t.name})`,
      filename: '',
      line_no: 0,
      duration: 0,
    })),
  };
}
