import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { GRADING_CHROMIUM_ARGS } from './chromiumFlags';
import { GraderFault } from './GraderFault';

/** The part of Playwright's API the CLI uses. */
export interface BrowserLike {
  newContext(options: {
    viewport: { width: number; height: number };
    deviceScaleFactor: number;
  }): Promise<{ newPage(): Promise<PageOfCli>; close(): Promise<void> }>;
  /** False once the browser has gone (it crashed, or was killed). */
  isConnected(): boolean;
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
      timeout: number;
    }): Promise<{ wsEndpoint(): string; kill(): Promise<void> }>;
    connect(wsEndpoint: string, options: { timeout: number }): Promise<BrowserLike>;
    executablePath(): string;
  };
}

/** How long Chromium may take to start and answer before it is BROWSER_UNAVAILABLE. */
export const LAUNCH_TIMEOUT_MS = 15_000;
const INSTALL = 'npx playwright install --with-deps chromium';

/** Playwright from the user's project (`playwright`, else `playwright-core`), else from next to this package. */
export async function importPlaywright(): Promise<{ module: PlaywrightModule; name: string; path: string }> {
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
      return { module: loaded.chromium ? loaded : (loaded.default as PlaywrightModule), name, path };
    }
  }
  throw new GraderFault(
    'PLAYWRIGHT_MISSING',
    'Playwright is not installed in this folder nor next to shading-viewports',
    "run npm install --save-dev playwright in the course's folder (playwright-core works too)",
  );
}

/** The Chromium to start: CHROMIUM_PATH, else Playwright's own when installed, else /usr/bin/chromium. */
export function chooseChromium(module: PlaywrightModule): { path: string; from: string } {
  const fromEnvironment = process.env.CHROMIUM_PATH;
  if (fromEnvironment) {
    if (!existsSync(fromEnvironment))
      throw new GraderFault(
        'BROWSER_UNAVAILABLE',
        `CHROMIUM_PATH is ${fromEnvironment}, which does not exist`,
        `point CHROMIUM_PATH at a Chromium that runs here, or unset it and run ${INSTALL}`,
      );
    return { path: fromEnvironment, from: 'CHROMIUM_PATH' };
  }
  let own = '';
  try {
    own = module.chromium.executablePath();
  } catch {
    // a Playwright that knows no browser for this platform
  }
  if (own && existsSync(own)) return { path: own, from: "Playwright's own" };
  if (existsSync('/usr/bin/chromium')) return { path: '/usr/bin/chromium', from: '/usr/bin/chromium' };
  throw new GraderFault(
    'BROWSER_UNAVAILABLE',
    "no Chromium: CHROMIUM_PATH is not set, Playwright's own is not installed and /usr/bin/chromium does not exist",
    `run ${INSTALL} (or set CHROMIUM_PATH to a Chromium that runs here)`,
  );
}

/** The lines the browser printed, from Playwright's launch log (`[pid=…][err] …`). */
function printed(message: string): string {
  return message
    .split('\n')
    .map((line) => /^\[pid=\d+\]\[(?:err|out)\] (.*)$/.exec(line)?.[1]?.trim() ?? '')
    .filter(Boolean)
    .slice(0, 3)
    .join(' / ');
}

/** Why Chromium did not start, as a BROWSER_UNAVAILABLE fault with its fix. */
function startFailure(chosen: { path: string; from: string }, error: unknown): GraderFault {
  const message = (error as Error).message ?? String(error);
  const said = printed(message);
  const timedOut = /Timeout \d+ms exceeded/.test(message);
  const what = `Chromium (${chosen.path}, ${chosen.from}) did not start${timedOut ? ` within ${LAUNCH_TIMEOUT_MS / 1000} s` : ''}: ${message.split('\n')[0]}${said ? `; it printed "${said}"` : ''}`;
  const fix = /snap/i.test(said)
    ? `this Chromium is a snap wrapper, which does not run in a container: run ${INSTALL}${chosen.from === 'CHROMIUM_PATH' ? ' and unset CHROMIUM_PATH' : ''}`
    : `run ${chosen.path} --headless --version by hand to see why, or use Playwright's own: ${INSTALL} installs it with its system libraries`;
  return new GraderFault('BROWSER_UNAVAILABLE', what, fix);
}

/**
 * Kills what is left of a browser Playwright gave up on (a wrapper script that does not pass signals on, and its
 * children): each child process of this one started with Playwright's `--remote-debugging-pipe`, with its process
 * group (Playwright starts the browser as a group of its own). Linux only; elsewhere nothing.
 */
function killLeftBrowsers(): void {
  let entries: string[];
  try {
    entries = readdirSync('/proc').filter((name) => /^\d+$/.test(name));
  } catch {
    return;
  }
  for (const pid of entries) {
    try {
      const stat = readFileSync(`/proc/${pid}/stat`, 'utf8');
      const parent = Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]);
      if (parent !== process.pid) continue;
      if (!readFileSync(`/proc/${pid}/cmdline`, 'utf8').includes('--remote-debugging-pipe')) continue;
      process.kill(-Number(pid), 'SIGKILL');
    } catch {
      // gone meanwhile, or not ours to read
    }
  }
}

/**
 * The Chromium of `chooseChromium`, started headless with the suite's flags, as a server the CLI connects to, so that
 * `kill` ends it at once even when a shader hangs it (a hung browser may take many seconds to close). A Chromium that
 * does not start, or does not answer within LAUNCH_TIMEOUT_MS, is a BROWSER_UNAVAILABLE fault, and nothing of it is
 * left running.
 */
export async function launchChromium(): Promise<{ browser: BrowserLike; executable: string; kill(): Promise<void> }> {
  const { module } = await importPlaywright();
  const chosen = chooseChromium(module);
  let server: { wsEndpoint(): string; kill(): Promise<void> } | undefined;
  try {
    server = await module.chromium.launchServer({
      executablePath: chosen.path,
      args: GRADING_CHROMIUM_ARGS,
      headless: true,
      timeout: LAUNCH_TIMEOUT_MS,
    });
    const browser = await module.chromium.connect(server.wsEndpoint(), { timeout: LAUNCH_TIMEOUT_MS });
    const started = server;
    return { browser, executable: chosen.path, kill: () => started.kill() };
  } catch (error) {
    await server?.kill().catch(() => undefined);
    killLeftBrowsers();
    throw startFailure(chosen, error);
  }
}
