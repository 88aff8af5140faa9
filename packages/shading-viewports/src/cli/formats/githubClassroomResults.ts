import type { SubmissionResult } from '../gradingResults';
import { hundredths } from './largestRemainder';
import { submissionTests, type TestScene } from './submissionTests';

/** One runner's result as GitHub Classroom's autograding reporter reads it (before its base64). */
export interface ClassroomRunner {
  /** The runner's name: letters and digits (the reporter reads it from `<NAME>_RESULTS`). */
  name: string;
  result: {
    version: 1;
    status: 'pass' | 'fail' | 'error';
    max_score: number;
    tests: { name: string; status: 'pass' | 'fail' | 'error'; score: number; message: string }[];
  };
}

function runner(name: string, test: string, status: 'pass' | 'fail' | 'error', max: number, message: string) {
  const score = status === 'pass' ? max : 0;
  const tests = [
    {
      name: test,
      status,
      score,
      message,
      test_code: `shading-viewports grade (${test})`,
      filename: '',
      line_no: 0,
      duration: 0,
    },
  ];
  return { name, result: { version: 1 as const, status, max_score: max, tests } };
}

/**
 * One submission as runners of GitHub Classroom's autograding reporter. The reporter counts a runner two ways: its
 * notice (what Classroom records) adds the tests' `score`s against the runners' `max_score`s; its table and points
 * output take (passed tests / tests) × `max_score` for each runner. Each runner here holds one test whose score is 0 or
 * its `max_score`, so both count the same: one runner per visible scene and model (`phong2`: the Phong model in the
 * second scene), the points a test earned but not all of (graded scoring) split into a passed runner of what it
 * earned and a failed one of the rest (`phong2lost`), and the hidden scenes one runner (and its `hiddenlost`) of
 * their points only, named by no scene. A test worth no points has no runner.
 */
export function githubClassroomRunners(submission: SubmissionResult, scenes: readonly TestScene[]): ClassroomRunner[] {
  const tests = submissionTests(submission, scenes);
  const runners: ClassroomRunner[] = [];
  const add = (
    id: string,
    test: string,
    status: 'pass' | 'fail' | 'error',
    earned: number,
    max: number,
    message: string,
  ) => {
    if (earned > 0)
      runners.push(
        runner(id, test, 'pass', earned, earned < max ? `${test}: ${earned} of ${max} points. ${message}` : message),
      );
    if (max - earned > 0.001)
      runners.push(
        runner(
          earned > 0 ? `${id}lost` : id,
          test,
          status === 'pass' ? 'fail' : status,
          hundredths(max - earned),
          message,
        ),
      );
  };
  for (const t of tests.filter((t) => !t.hidden))
    add(
      `${t.model.replace(/[^A-Za-z0-9]/g, '').toLowerCase()}${t.scene + 1}`,
      t.name,
      t.status,
      t.points,
      t.maxPoints,
      t.output,
    );
  const hidden = tests.filter((t) => t.hidden);
  if (hidden.length > 0) {
    const earned = hundredths(hidden.reduce((sum, t) => sum + t.points, 0));
    const max = hundredths(hidden.reduce((sum, t) => sum + t.maxPoints, 0));
    add(
      'hidden',
      'hidden scenes',
      'fail',
      earned,
      max,
      `${hidden.length} tests are hidden until after the due date; their points count.`,
    );
  }
  return runners;
}

/** The runners as base64, each as the reporter reads `<NAME>_RESULTS`. */
export function classroomBase64(runners: readonly ClassroomRunner[]): Record<string, string> {
  return Object.fromEntries(runners.map((r) => [r.name, Buffer.from(JSON.stringify(r.result)).toString('base64')]));
}
