// Proves that a submission's time budget counts the browser's work only: page calls that take 40 ms each, with 150 ms
// of the grader's own work between them (as the reference pictures and the diagnosis take on a loaded machine), fit
// a budget of 300 ms though they take over a second in all; a call that never answers fails with TimeLimit once the
// calls before it and it have used the budget, not sooner; and calls that overlap count their time once. It uses a
// fake page; a real loop in a shader is modelTimeLimit.test.ts.
import { expect, it } from 'vitest';
import { TimeLimit, drawBudget } from '../../packages/shading-viewports/src/cli/drawBudget';
import type { PageOfCli } from '../../packages/shading-viewports/src/cli/launchChromium';

const wait = (ms: number) => new Promise((done) => setTimeout(done, ms));

/** A page whose every call answers after `ms`, or never when `ms` is Infinity. */
function fakePage(ms: () => number): PageOfCli {
  const answer = <T>(value: T) =>
    new Promise<T>((done) => {
      const after = ms();
      if (Number.isFinite(after)) setTimeout(() => done(value), after);
    });
  return {
    goto: () => answer(null),
    evaluate: () => answer(undefined as never),
    waitForFunction: () => answer(true),
    on: () => undefined,
  };
}

it("the grader's own work between page calls costs nothing of the budget", async () => {
  const { page, spent } = drawBudget(
    fakePage(() => 40),
    300,
  );
  const started = performance.now();
  for (let i = 0; i < 6; i++) {
    await page.evaluate(() => 1, null);
    await wait(150); // the grader's work in Node
  }
  expect(performance.now() - started).toBeGreaterThan(1000);
  expect(spent()).toBeGreaterThanOrEqual(6 * 40 - 5);
  expect(spent()).toBeLessThan(300);
});

it('a call that never answers is TimeLimit when the budget is used up, counting the calls before it', async () => {
  let calls = 0;
  const { page, spent } = drawBudget(
    fakePage(() => (++calls <= 2 ? 100 : Infinity)),
    400,
  );
  await page.waitForFunction(() => true, '');
  await wait(300);
  await page.evaluate(() => 1, null);
  const started = performance.now();
  await expect(page.evaluate(() => 1, null)).rejects.toBeInstanceOf(TimeLimit);
  // 200 ms were spent by the two calls before: the third had the 200 ms left, not the whole 400.
  const waited = performance.now() - started;
  expect(waited).toBeGreaterThan(150);
  expect(waited).toBeLessThan(350);
  expect(spent()).toBeGreaterThanOrEqual(390);
});

it('calls that overlap count their time once', async () => {
  const { page, spent } = drawBudget(
    fakePage(() => 100),
    1000,
  );
  await Promise.all([page.evaluate(() => 1, null), page.evaluate(() => 2, null), page.goto('about:blank')]);
  expect(spent()).toBeGreaterThanOrEqual(95);
  expect(spent()).toBeLessThan(250);
});
