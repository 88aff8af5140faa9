// The browsers of the cross-browser spec behind one small interface: Firefox ESR through puppeteer-core over WebDriver
// BiDi, WebKitGTK's MiniBrowser through WebKitWebDriver with selenium-webdriver. Both are Debian's packages.
import { spawn, type ChildProcess } from 'node:child_process';
import { existsSync } from 'node:fs';
import puppeteer from 'puppeteer-core';
import { Builder, Capabilities, Key, Origin, type WebDriver } from 'selenium-webdriver';
import { freePort, waitForUrl } from './freePort';

export const FIREFOX = '/usr/bin/firefox-esr';
export const WEBKIT_DRIVER = '/usr/bin/WebKitWebDriver';
export const MINIBROWSER = '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';

/** A JSON value handed to a page script. */
export type Json = string | number | boolean | null | Json[] | { [key: string]: Json };

/** One browser window driving one page. */
export interface BrowserSession {
  /** Opens a URL and waits for its load event. */
  goto(url: string): Promise<void>;
  /**
   * Runs `source`, the source of a function (a string, so that no transform of the test's own code reaches the page),
   * in the page with `args`, and resolves with its (awaited) JSON result. The caller names the result's type.
   */
  run<T>(source: string, ...args: Json[]): Promise<T>;
  /** Presses the mouse at (x, y) of the page's viewport (CSS pixels), moves it by (dx, dy) in steps and lets go. */
  drag(x: number, y: number, dx: number, dy: number): Promise<void>;
  /** Presses and releases one key of the keyboard, or types a text, where the focus is. */
  press(key: SessionKey): Promise<void>;
  type(text: string): Promise<void>;
  close(): Promise<void>;
}

/** The keys a session can press (named as Playwright and puppeteer name them). */
export type SessionKey = 'Tab' | 'Enter' | 'Home' | 'End' | 'ArrowRight' | 'Backspace';
const WEBDRIVER_KEYS: Record<SessionKey, string> = {
  Tab: Key.TAB,
  Enter: Key.ENTER,
  Home: Key.HOME,
  End: Key.END,
  ArrowRight: Key.ARROW_RIGHT,
  Backspace: Key.BACK_SPACE,
};

/** Why a browser cannot run here, or null when it can. */
export function missing(browser: 'firefox' | 'firefox-headless' | 'webkit'): string | null {
  const files = browser === 'webkit' ? [WEBKIT_DRIVER, MINIBROWSER] : [FIREFOX];
  const absent = files.filter((file) => !existsSync(file));
  if (absent.length)
    return `${absent.join(' and ')} not installed (apt-get install firefox-esr webkit2gtk-driver xvfb; .ci/run does)`;
  if (browser !== 'firefox-headless' && !process.env.DISPLAY)
    return 'no X display (run it under xvfb-run -a, as npm run test:browsers does)';
  return null;
}

const STEPS = 4;

/**
 * Firefox ESR over WebDriver BiDi: in a window (it has WebGL here only there), or headless without WebGL. Headless
 * Firefox has none here only while it has no X display (under xvfb-run it finds llvmpipe): without WebGL it is
 * started with no DISPLAY and with WebGL turned off (webgl.disabled), so that it is a browser without WebGL on any
 * machine.
 */
export async function openFirefox(mode: 'window' | 'headless-without-webgl'): Promise<BrowserSession> {
  const headless = mode === 'headless-without-webgl';
  const env = { ...process.env };
  if (headless) delete env.DISPLAY;
  const browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: FIREFOX,
    headless,
    env,
    defaultViewport: { width: 1280, height: 800 },
    args: ['--width=1280', '--height=900'],
    ...(headless ? { extraPrefsFirefox: { 'webgl.disabled': true } } : {}),
  });
  const page = await browser.newPage();
  return {
    async goto(url) {
      await page.goto(url, { waitUntil: 'load' });
    },
    async run<T>(source: string, ...args: Json[]) {
      return (await page.evaluate(`(${source})(...${JSON.stringify(args)})`)) as T;
    },
    async drag(x, y, dx, dy) {
      await page.mouse.move(x, y);
      await page.mouse.down();
      await page.mouse.move(x + dx, y + dy, { steps: STEPS });
      await page.mouse.up();
    },
    async press(key) {
      await page.keyboard.press(key);
    },
    async type(text) {
      await page.keyboard.type(text);
    },
    async close() {
      await browser.close();
    },
  };
}

/** WebKitGTK's MiniBrowser in automation mode, through its own WebKitWebDriver on a free port. */
export async function openWebKit(): Promise<BrowserSession> {
  const port = await freePort();
  const service: ChildProcess = spawn(WEBKIT_DRIVER, [`--port=${port}`], { stdio: 'ignore' });
  let driver: WebDriver;
  try {
    await waitForUrl(`http://127.0.0.1:${port}/status`, 10_000);
    const capabilities = new Capabilities({
      browserName: 'MiniBrowser',
      'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation'] },
    });
    driver = await new Builder().usingServer(`http://127.0.0.1:${port}`).withCapabilities(capabilities).build();
    await driver.manage().window().setRect({ width: 1280, height: 900 });
  } catch (error) {
    service.kill();
    throw error;
  }
  return {
    async goto(url) {
      await driver.get(url);
    },
    async run<T>(source: string, ...args: Json[]) {
      return (await driver.executeScript(`return (${source})(...arguments)`, ...args)) as T;
    },
    async drag(x, y, dx, dy) {
      let actions = driver
        .actions({ async: true })
        .move({ x: Math.round(x), y: Math.round(y), origin: Origin.VIEWPORT })
        .press();
      for (let step = 1; step <= STEPS; step++) {
        actions = actions.move({
          x: Math.round(x + (dx * step) / STEPS),
          y: Math.round(y + (dy * step) / STEPS),
          origin: Origin.VIEWPORT,
          duration: 50,
        });
      }
      await actions.release().perform();
    },
    async press(key) {
      await driver.actions({ async: true }).sendKeys(WEBDRIVER_KEYS[key]).perform();
    },
    async type(text) {
      await driver.actions({ async: true }).sendKeys(text).perform();
    },
    async close() {
      try {
        await driver.quit();
      } finally {
        service.kill();
      }
    },
  };
}
