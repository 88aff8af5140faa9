// Proves that the grading report (report.html, as `shading-viewports grade` writes it for a small class of a passing
// submission, a failing one and one with a compile error) has no WCAG 2.1 A or AA violation by axe at 1280 and 320 px,
// nothing scrolling sideways at 320 px, headings by submission, model and scene, a table whose headers are scoped,
// pictures whose alternative text says what each shows and the scene's verdict with the numbers of results.json, and
// a focus ring of at least 3:1 on every Tab stop.
// It does not judge whether the words are well chosen.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { GradingResults } from '../../packages/shading-viewports/src/cli/gradingResults';
import { focusRings, violations, WIDTHS } from './a11yAudit';
import { expect, test } from './support';

const SUBMISSIONS = 'tests/fixtures/submissions';

/** Grades three fixture submissions (two models, one small scene) with the built CLI; returns the out folder. */
function gradeSmallClass(): string {
  const folder = mkdtempSync(join(tmpdir(), 'shading-viewports-report-'));
  const config = JSON.parse(readFileSync(join(SUBMISSIONS, 'grading.config.json'), 'utf8')) as {
    models: Record<string, unknown>;
  };
  const small = {
    ...config,
    models: { flat: config.models.flat, phong: config.models.phong },
    scenes: [{ name: 'teapot, 240 x 200', mesh: 'teapot', width: 240, height: 200 }],
  };
  writeFileSync(join(folder, 'grading.json'), JSON.stringify(small));
  const out = join(folder, 'out');
  const graded = spawnSync(
    'node',
    [
      'packages/shading-viewports/dist/cli.js',
      'grade',
      ...['own-es300', 'own-es300-flipped-specular', 'ntu-icg-s3131212'].map((name) => join(SUBMISSIONS, name)),
      '--config',
      join(folder, 'grading.json'),
      '--out',
      out,
    ],
    { encoding: 'utf8', timeout: 120_000 },
  );
  // 1: graded, and some submission failed (the class is made so).
  expect(graded.status, graded.stderr).toBe(1);
  return out;
}

test('report.html: axe finds no WCAG 2.1 AA violation at 1280 and 320 px; headings, table headers and picture alternatives', async ({
  page,
}) => {
  const out = gradeSmallClass();
  const results = JSON.parse(readFileSync(join(out, 'results.json'), 'utf8')) as GradingResults;
  expect(results.submissions.map((s) => [s.name, s.passed])).toEqual([
    ['ntu-icg-s3131212', false],
    ['own-es300', true],
    ['own-es300-flipped-specular', false],
  ]);
  const found: string[] = [];
  for (const width of WIDTHS) {
    await page.setViewportSize({ width, height: 800 });
    await page.goto(pathToFileURL(join(out, 'report.html')).href);
    found.push(...(await violations(page, `${width} px`)));
    const sideways = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
    expect(sideways, `${width} px: the page scrolls sideways`).toBeLessThanOrEqual(0);
  }
  expect(found, "report.html: axe's violations").toEqual([]);
  // Every Tab stop (the summary's scrolling region, its links) shows a ring of at least 3:1, at 320 px.
  const rings = await focusRings(page, '*', 20);
  expect(rings.stops).toHaveLength(1 + results.submissions.length);
  expect(rings.failures).toEqual([]);

  await expect(page).toHaveTitle('Grading report: 1 of 3 submissions passed');
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  await expect(page.getByRole('main')).toHaveCount(1);
  await expect(page.getByRole('heading', { level: 1 })).toHaveText('Grading report: 1 of 3 submissions passed');
  await expect(page.getByRole('heading', { level: 2 })).toHaveText(
    results.submissions.map((s) => new RegExp(`^${s.name}: ${s.passed ? 'pass' : 'fail'}, [\\d.]+ of [\\d.]+ points$`)),
  );
  // A model's heading, then a heading for each of its scenes with the scene's verdict.
  await expect(page.getByRole('heading', { level: 3 })).toHaveText([
    'flat: SHADER_COMPILE',
    'phong: fail',
    'flat: pass',
    'phong: pass',
    'flat: fail',
    'phong: fail',
  ]);
  const scenes = results.submissions.flatMap((s) => Object.values(s.models).flatMap((m) => m.scenes));
  await expect(page.getByRole('heading', { level: 4 })).toHaveText(
    // A scene that was not drawn (a compile error) has no size to give.
    scenes.map(
      (scene) => `teapot, 240 x 200${scene.pictures ? ' (240 × 200)' : ''}: ${scene.passed ? 'pass' : 'fail'}`,
    ),
  );

  // The summary table: column headers, and each row headed by its submission.
  const table = page.getByRole('table');
  await expect(table.locator('thead th[scope="col"]')).toHaveText(['submission', 'all', 'flat', 'phong']);
  await expect(table.locator('tbody th[scope="row"]')).toHaveText(results.submissions.map((s) => s.name));
  await expect(table.getByRole('row').nth(1).getByRole('cell')).toHaveText(['fail', 'SHADER_COMPILE', 'fail']);

  // Each picture says what it shows and its scene's verdict with the numbers results.json holds.
  const pictured = results.submissions.flatMap((s) =>
    Object.entries(s.models).flatMap(([model, m]) =>
      m.scenes.filter((scene) => scene.pictures).map((scene) => ({ model, scene })),
    ),
  );
  expect(pictured).toHaveLength(5);
  const alts = await page.locator('img').evaluateAll((images) => images.map((i) => i.getAttribute('alt') ?? ''));
  const expected = pictured.flatMap(({ model, scene }) => {
    const numbers = `${scene.passed ? 'pass' : 'fail'}, mean error ${scene.meanError!.toFixed(3)} levels, ${(100 * scene.offFraction!).toFixed(2)} % of ${scene.compared} pixels off, worst ${scene.worstError}`;
    return [
      `The submission's ${model} shading of teapot, 240 x 200: ${numbers}`,
      `The reference ${model} shading of teapot, 240 x 200: ${numbers}`,
      `The difference of the submission's ${model} shading of teapot, 240 x 200 from the reference (black where equal, brighter with the error, red more than the tolerance off, blue not compared): ${numbers}`,
    ];
  });
  expect(alts.filter((alt) => !alt.startsWith('The mistake'))).toEqual(expected);
});
