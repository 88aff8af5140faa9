import { existsSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { CHROMIUM_ARGS } from './chromiumFlags';
import { UsageError } from './gradingConfig';

/** The part of Playwright's API the CLI uses. */
export interface BrowserLike {
  newContext(options: {
    viewport: { width: number; height: number };
    deviceScaleFactor: number;
  }): Promise<{ newPage(): Promise<PageOfCli>; close(): Promise<void> }>;
  close(): Promise<void>;
}

/** The part of a Playwright page the CLI uses (a superset of the testing module's PageLike). */
export interface PageOfCli {
  goto(url: string): Promise<unknown>;
  waitForFunction(
    pageFunction: (arg: string) => boolean,
    arg: string,
    options?: { timeout?: number },
  ): Promise<unknown>;
  evaluate<R, Arg>(pageFunction: (arg: Arg) => R | Promise<R>, arg: Arg): Promise<R>;
  on(event: 'console', listener: (message: { type(): string; text(): string }) => void): void;
  on(event: 'pageerror', listener: (error: Error) => void): void;
}

interface PlaywrightModule {
  chromium: {
    launchServer(options: {
      executablePath?: string;
      args: string[];
      headless: boolean;
    }): Promise<{ wsEndpoint(): string; kill(): Promise<void> }>;
    connect(wsEndpoint: string): Promise<BrowserLike>;
  };
}

/** Playwright from the user's project (`playwright`, else `playwright-core`), else from next to this package. */
async function importPlaywright(): Promise<{ module: PlaywrightModule; name: string }> {
  const places = [createRequire(join(process.cwd(), 'package.json')), createRequire(import.meta.url)];
  for (const require of places) {
    for (const name of ['playwright', 'playwright-core']) {
      let path: string;
      try {
        path = require.resolve(name);
      } catch {
        continue;
      }
      const loaded = (await import(pathToFileURL(path).href)) as PlaywrightModule & { default?: PlaywrightModule };
      return { module: loaded.chromium ? loaded : (loaded.default as PlaywrightModule), name };
    }
  }
  throw new UsageError(
    'grading needs Playwright in your project: npm install --save-dev playwright (or playwright-core)',
  );
}

/**
 * Chromium from CHROMIUM_PATH, else /usr/bin/chromium, else Playwright's own, started headless with the suite's flags,
 * as a server the CLI connects to, so that `kill` ends it at once even when a shader hangs it (a hung browser may
 * take many seconds to close).
 */
export async function launchChromium(): Promise<{ browser: BrowserLike; executable: string; kill(): Promise<void> }> {
  const { module } = await importPlaywright();
  const fromEnvironment = process.env.CHROMIUM_PATH;
  if (fromEnvironment && !existsSync(fromEnvironment))
    throw new UsageError(`CHROMIUM_PATH is ${fromEnvironment}, which does not exist`);
  const executablePath = fromEnvironment ?? (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);
  try {
    const server = await module.chromium.launchServer({
      ...(executablePath ? { executablePath } : {}),
      args: CHROMIUM_ARGS,
      headless: true,
    });
    const browser = await module.chromium.connect(server.wsEndpoint());
    return { browser, executable: executablePath ?? "Playwright's Chromium", kill: () => server.kill() };
  } catch (error) {
    throw new UsageError(
      `Chromium did not start (${executablePath ?? "Playwright's own; run npx playwright install chromium, or set CHROMIUM_PATH"}): ${(error as Error).message.split('\n')[0]}`,
    );
  }
}
