import type { ChromiumSession } from './ChromiumSession';
import type { PageOfCli } from './launchChromium';
import { launchChromium } from './launchChromium';

/** Within `ms`, or gives up waiting (a browser hung in a draw call may never answer its close). */
async function within(promise: Promise<unknown>, ms: number): Promise<void> {
  let timer: NodeJS.Timeout | undefined;
  await Promise.race([promise.catch(() => undefined), new Promise((done) => (timer = setTimeout(done, ms)))]);
  clearTimeout(timer);
}

/** Starts Chromium; each page gets `viewport` and `deviceScaleFactor` and is set up by `prepare` (the grading page). */
export async function startChromiumSession(
  context: { viewport: { width: number; height: number }; deviceScaleFactor: number },
  prepare: (page: PageOfCli) => Promise<void>,
): Promise<ChromiumSession> {
  const first = await launchChromium();
  let browser: ReturnType<typeof launchChromium> = Promise.resolve(first);
  let generation = 0;
  return {
    executable: first.executable,
    get generation() {
      return generation;
    },
    async newPage() {
      for (;;) {
        const born = generation;
        try {
          const context_ = await (await browser).browser.newContext(context);
          const page = await context_.newPage();
          await prepare(page);
          return { page, generation: born, close: () => within(context_.close(), 5000) };
        } catch (error) {
          if (born === generation) throw error; // not a restart meanwhile: a real failure
        }
      }
    },
    async restart(from) {
      if (from !== generation) return;
      generation++;
      const old = browser;
      // The hung browser is killed (closing it may take many seconds), then the class goes on in a new one; a page
      // asked for meanwhile waits for the new one.
      browser = within(
        old.then((b) => b.kill()),
        10_000,
      ).then(() => launchChromium());
      await browser;
    },
    async close() {
      await within(
        browser.then((b) => b.browser.close()),
        10_000,
      );
      await within(
        browser.then((b) => b.kill()),
        10_000,
      );
    },
  };
}
