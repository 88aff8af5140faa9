import type { PageOfCli } from './launchChromium';

/** Thrown by a page call of `drawBudget` once the browser's work has used up the budget. */
export class TimeLimit extends Error {}

/**
 * `page` with a time budget of `ms` for the browser's work alone: only the time while one of its calls (`goto`,
 * `evaluate`, `waitForFunction`) is pending counts, so that the grader's own work between them (the reference
 * pictures, the diagnosis, the PNGs), and the waits for a CPU on a loaded machine while it does it, cost a submission
 * nothing. A call still pending when the budget runs out fails with `TimeLimit` (a shader that loops forever hangs
 * its call). `spent()` is the time counted so far, in ms.
 */
export function drawBudget(page: PageOfCli, ms: number): { page: PageOfCli; spent(): number } {
  let spent = 0;
  let pending = 0;
  let since = 0;
  const counted = () => spent + (pending > 0 ? performance.now() - since : 0);
  const budgeted = <T>(call: () => Promise<T>): Promise<T> => {
    if (pending++ === 0) since = performance.now();
    let timer: NodeJS.Timeout | undefined;
    const limit = new Promise<never>((_, fail) => {
      timer = setTimeout(() => fail(new TimeLimit()), Math.max(0, ms - counted()));
    });
    return Promise.race([call(), limit]).finally(() => {
      clearTimeout(timer);
      if (--pending === 0) spent += performance.now() - since;
    });
  };
  const wrapped: PageOfCli = {
    goto: (url) => budgeted(() => page.goto(url)),
    evaluate: (pageFunction, arg) => budgeted(() => page.evaluate(pageFunction, arg)),
    waitForFunction: (pageFunction, arg, options) => budgeted(() => page.waitForFunction(pageFunction, arg, options)),
    on: page.on.bind(page),
  };
  return { page: wrapped, spent: counted };
}
