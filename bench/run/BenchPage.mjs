// @ts-check
// Pages: one browser per page kind, so neither page is ever a background tab (background tabs get their animation
// frames throttled, which showed up as 1-second frames).
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { basename, join } from 'node:path';
import { summariseProfile } from '../lib/profile.mjs';
import { OUT_DIR, PROFILE_DIR, ROOT, results } from './setup.mjs';

export class BenchPage {
  constructor(kind, browser, base, viewport = { width: 1600, height: 900 }) {
    this.kind = kind;
    this.browser = browser;
    this.base = base;
    this.viewport = viewport;
    this.page = null;
    this.cdp = null;
  }

  async open(path) {
    if (!this.page) {
      const context = await this.browser.newContext({ viewport: this.viewport, deviceScaleFactor: 1 });
      this.page = await context.newPage();
      this.page.on('pageerror', (error) => results.pageErrors.push(`${this.kind}: ${error.message}`));
      this.page.on('console', (message) => {
        if (message.type() === 'error') results.pageErrors.push(`${this.kind}: console.error: ${message.text()}`);
      });
      this.cdp = await context.newCDPSession(this.page);
    }
    await this.page.goto(`${this.base}/${path}`);
    await this.page.waitForFunction(() =>
      ['bench', 'parseBench', 'handoffBench', 'wallBench'].some((name) => window[name] !== undefined),
    );
  }

  evaluate(fn, arg) {
    return this.page.evaluate(fn, arg);
  }

  async heap() {
    await this.cdp.send('HeapProfiler.collectGarbage');
    await this.cdp.send('HeapProfiler.collectGarbage');
    const usage = await this.cdp.send('Runtime.getHeapUsage');
    return {
      usedSize: usage.usedSize,
      backingStorageSize: usage.backingStorageSize ?? null,
      totalSize: usage.totalSize,
    };
  }

  async startProfile() {
    await this.cdp.send('Profiler.enable');
    await this.cdp.send('Profiler.setSamplingInterval', { interval: 250 });
    await this.cdp.send('Profiler.start');
  }

  async stopProfile(name) {
    const { profile } = await this.cdp.send('Profiler.stop');
    mkdirSync(PROFILE_DIR, { recursive: true });
    const file = join(PROFILE_DIR, `${name}.cpuprofile`);
    writeFileSync(file, JSON.stringify(profile));
    const fileOf = (url) => {
      const local = join(OUT_DIR, 'assets', basename(new URL(url, this.base).pathname));
      return url.startsWith(this.base) && existsSync(local) ? local : null;
    };
    return { file, ...summariseProfile(profile, fileOf, ROOT) };
  }
}

export const pageFor = {
  component: 'component.html',
  baseline: 'baseline.html',
  componentNoPanel: 'component.html?controls=0',
};

/** The browser each page kind runs in (the panel-less component shares the component's). */
export const browserOf = { component: 'component', baseline: 'baseline', componentNoPanel: 'component' };
