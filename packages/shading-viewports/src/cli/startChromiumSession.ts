import type { ChromiumSession } from './ChromiumSession';
import type { PageOfCli } from './launchChromium';
import { launchChromium } from './launchChromium';
import { GraderFault } from './GraderFault';

/** How long a new grading page may take to open and load the element before it is PAGE_UNRESPONSIVE. */
export const PAGE_OPEN_TIMEOUT_MS = 15_000;

/** `promise`, or a PAGE_UNRESPONSIVE fault after `ms` (its own failures become PAGE_CRASHED or stay as they are). */
async function opened<T>(promise: Promise<T>, ms: number): Promise<T> {
  let timer: NodeJS.Timeout | undefined;
  const late = new Promise<never>((_, fail) => {
    timer = setTimeout(
      () =>
        fail(
          new GraderFault(
            'PAGE_UNRESPONSIVE',
            `the grading page did not open within ${ms / 1000} s (it stopped answering, or crashed unseen)`,
            'run npx shading-viewports doctor: Chromium starts but its pages do not answer (too little memory, or a broken install)',
          ),
        ),
      ms,
    );
  });
  try {
    return await Promise.race([promise, late]);
  } catch (error) {
    if (error instanceof GraderFault) throw error;
    const message = (error as Error).message?.split('\n')[0] ?? String(error);
    if (/crash/i.test(message))
      throw new GraderFault(
        'PAGE_CRASHED',
        `the grading page crashed as it opened (${message})`,
        'run npx shading-viewports doctor: Chromium starts but its pages crash (too little memory, or missing system libraries: npx playwright install --with-deps chromium)',
      );
    throw error;
  } finally {
    clearTimeout(timer);
  }
}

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
  const restart = async (from: number) => {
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
  };
  return {
    executable: first.executable,
    get generation() {
      return generation;
    },
    async newPage() {
      let restarted = false;
      for (;;) {
        const born = generation;
        let context_: { close(): Promise<void> } | undefined;
        try {
          return await opened(
            (async () => {
              const made = await (await browser).browser.newContext(context);
              context_ = made;
              const page = await made.newPage();
              await prepare(page);
              return { page, generation: born, close: () => within(made.close(), 5000) };
            })(),
            PAGE_OPEN_TIMEOUT_MS,
          );
        } catch (error) {
          if (context_) await within(context_.close(), 5000);
          if (born !== generation) continue; // restarted meanwhile: open it in the new browser
          // A browser that went (a crash that took more than a page) is started again, once.
          if (!restarted && !(await browser).browser.isConnected()) {
            restarted = true;
            await restart(born);
            continue;
          }
          throw error; // a real failure
        }
      }
    },
    restart,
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
