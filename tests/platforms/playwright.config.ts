import { defineConfig } from '@playwright/test';
import base, { CHROMIUM_ARGS } from '../../playwright.config';

// The course-platform recipes' test (npm run test:platforms): real site generators, so not part of npm test.
// Same browser and flags as the visual suite; the spec builds and serves its own sites.
export default defineConfig({
  testDir: '.',
  timeout: 600_000,
  expect: { timeout: 60_000 },
  workers: 1,
  retries: 0,
  reporter: [['list']],
  // No step waits without end: a hung page fails its test in a minute rather than at the test's own limit.
  use: {
    ...base.use,
    actionTimeout: 60_000,
    navigationTimeout: 60_000,
    launchOptions: { ...base.use?.launchOptions, args: CHROMIUM_ARGS },
  },
});
