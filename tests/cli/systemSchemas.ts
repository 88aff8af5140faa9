// The files each grading system reads, as their documentation describes them (the fields the issue lists), written
// as checks independent of the CLI's code: each returns the list of what is wrong, empty when the file fits.
const isNumber = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);
const isString = (v: unknown): v is string => typeof v === 'string';
const isObject = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);

function fields(
  where: string,
  value: unknown,
  spec: Record<string, (v: unknown) => boolean>,
  required: readonly string[],
): string[] {
  if (!isObject(value)) return [`${where} is not an object`];
  const wrong = Object.entries(spec)
    .filter(([key, ok]) => key in value && !ok(value[key]))
    .map(([key]) => `${where}.${key} is ${JSON.stringify(value[key])?.slice(0, 60)}`);
  return [...wrong, ...required.filter((key) => !(key in value)).map((key) => `${where}.${key} is missing`)];
}

const GRADESCOPE_VISIBILITY = ['hidden', 'after_due_date', 'after_published', 'visible'];

/** Gradescope's /autograder/results/results.json: score, output, visibility, stdout_visibility, tests[] (name, score, max_score, status, output, output_format, visibility). */
export function gradescopeProblems(file: unknown): string[] {
  const top = fields(
    'results',
    file,
    {
      score: isNumber,
      output: isString,
      output_format: (v) => ['text', 'html', 'simple_format', 'md', 'ansi'].includes(v as string),
      visibility: (v) => GRADESCOPE_VISIBILITY.includes(v as string),
      stdout_visibility: (v) => GRADESCOPE_VISIBILITY.includes(v as string),
      tests: Array.isArray,
    },
    ['score', 'tests'],
  );
  const tests = isObject(file) && Array.isArray(file.tests) ? file.tests : [];
  return [
    ...top,
    ...tests.flatMap((test, i) =>
      fields(
        `tests[${i}]`,
        test,
        {
          name: isString,
          score: isNumber,
          max_score: isNumber,
          status: (v) => v === 'passed' || v === 'failed',
          output: isString,
          output_format: (v) => ['text', 'html', 'simple_format', 'md', 'ansi'].includes(v as string),
          visibility: (v) => GRADESCOPE_VISIBILITY.includes(v as string),
        },
        ['name', 'score', 'max_score', 'status', 'output', 'visibility'],
      ),
    ),
  ];
}

/** PrairieLearn's /grade/results/results.json: gradable, score in [0, 1], tests[] (name, points, max_points, message, output), images[] ({ label, url: data URI }); at most 1 MB. */
export function prairieLearnProblems(text: string): string[] {
  if (Buffer.byteLength(text) > 1_000_000) return [`the file has ${Buffer.byteLength(text)} bytes, more than 1 MB`];
  const file: unknown = JSON.parse(text);
  const top = fields(
    'results',
    file,
    {
      gradable: (v) => typeof v === 'boolean',
      score: (v) => isNumber(v) && v >= 0 && v <= 1,
      message: isString,
      tests: Array.isArray,
      images: Array.isArray,
    },
    ['gradable', 'score'],
  );
  const list = (key: string) => (isObject(file) && Array.isArray(file[key]) ? (file[key] as unknown[]) : []);
  return [
    ...top,
    ...list('tests').flatMap((test, i) =>
      fields(
        `tests[${i}]`,
        test,
        { name: isString, points: isNumber, max_points: isNumber, message: isString, output: isString },
        ['name', 'points', 'max_points'],
      ),
    ),
    ...list('images').flatMap((image, i) =>
      fields(
        `images[${i}]`,
        image,
        { label: isString, url: (v) => isString(v) && /^data:image\/png;base64,[A-Za-z0-9+/]+=*$/.test(v) },
        ['label', 'url'],
      ),
    ),
  ];
}

/** GitHub Classroom's reporter: base64 of JSON with max_score and tests[] (name, status, score, message). */
export function githubClassroomProblems(base64: string): string[] {
  if (!/^[A-Za-z0-9+/]+=*$/.test(base64.trim())) return ['the result is not base64'];
  const file: unknown = JSON.parse(Buffer.from(base64, 'base64').toString('utf8'));
  const tests = isObject(file) && Array.isArray(file.tests) ? file.tests : [];
  return [
    ...fields('result', file, { max_score: isNumber, tests: Array.isArray }, ['max_score', 'tests']),
    ...tests.flatMap((test, i) =>
      fields(
        `tests[${i}]`,
        test,
        {
          name: isString,
          status: (v) => ['pass', 'fail', 'error'].includes(v as string),
          score: isNumber,
          message: isString,
        },
        ['name', 'status', 'score', 'message'],
      ),
    ),
  ];
}

/** A runner's result as the reporter reads it: what its arithmetic uses. */
export interface ReporterRunner {
  max_score: number;
  tests: { status: string; score: number }[];
}

/**
 * GitHub Classroom's autograding reporter's notice, the total Classroom records (classroom-resources/
 * autograding-grading-reporter, src/notify-classroom.js): every test's `score` of the runners that have a `max_score`,
 * against the sum of those `max_score`s.
 */
export function reporterNotice(runners: readonly ReporterRunner[]): { points: number; max: number } {
  let points = 0;
  let max = 0;
  for (const results of runners) {
    if (!results.max_score) continue;
    max += results.max_score;
    for (const test of results.tests) points += test.score;
  }
  return { points, max };
}
/**
 * The same reporter's table and its `Points` output (src/aggregate-results.js, src/helpers/test-helpers.js): for each
 * runner, (passed tests / tests) × `max_score` (0 when that is not a number), against the sum of the `max_score`s.
 */
export function reporterTable(runners: readonly ReporterRunner[]): { points: number; max: number } {
  let points = 0;
  let max = 0;
  for (const results of runners) {
    const passed = results.tests.filter((t) => t.status === 'pass').length;
    points += (passed / results.tests.length) * (results.max_score || 0) || 0;
    max += results.max_score || 0;
  }
  return { points, max };
}
