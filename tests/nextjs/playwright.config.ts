import { defineConfig } from '@playwright/test';
import base, { CHROMIUM_ARGS } from '../../playwright.config';

// The Next.js recipe's test (npm run test:nextjs): slow (a fresh install and `next build`), so not part of npm test.
// Same browser and flags as the visual suite; the spec starts its own `next start`.
export default defineConfig({
  testDir: '.',
  timeout: 900_000,
  expect: { timeout: 60_000 },
  workers: 1,
  retries: 0,
  reporter: [['list']],
  use: { ...base.use, launchOptions: { ...base.use?.launchOptions, args: CHROMIUM_ARGS } },
});
