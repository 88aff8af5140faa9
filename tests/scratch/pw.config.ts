import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS } from '../../playwright.config';
export default defineConfig({
  testDir: '.',
  timeout: 300_000,
  workers: 1,
  reporter: [['list']],
  use: { browserName: 'chromium', viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1, launchOptions: { executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS } },
});
