import { existsSync } from 'node:fs';
import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS } from './packages/shading-viewports/src/cli/chromiumFlags';

// Debian's Chromium unless CHROMIUM_PATH names another; without either, Playwright's own browser if it has one.
const executablePath = process.env.CHROMIUM_PATH ?? (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);

// Real WebGL2 on the CPU (ANGLE on SwiftShader): the one list of flags (CHROMIUM_ARGS), which the CLI and the benches
// use too. Baselines are made with exactly these flags. Exported for the specs that launch a browser of their own.
export { CHROMIUM_ARGS };

// Ports can be moved (SV_DEMO_PORT, SV_HARNESS_PORT, SV_EMBED_PORT, SV_EMBED_PARENT_PORT) so that two runs on one machine do not collide.
const demoPort = Number(process.env.SV_DEMO_PORT ?? 5173);
const harnessPort = Number(process.env.SV_HARNESS_PORT ?? 5174);
const embedPort = Number(process.env.SV_EMBED_PORT ?? 5175);
// A second origin for pages that frame dist/embed.html (an LMS page): the next port unless told.
const embedParentPort = Number(process.env.SV_EMBED_PARENT_PORT ?? embedPort + 1);
const DEMO_URL = `http://127.0.0.1:${demoPort}`;
const HARNESS_URL = `http://127.0.0.1:${harnessPort}`;
const EMBED_URL = `http://127.0.0.1:${embedPort}`;

export default defineConfig({
  testDir: 'tests/visual',
  snapshotPathTemplate: '{testDir}/__screenshots__/{testFileName}/{arg}{ext}',
  timeout: 90_000,
  expect: { timeout: 30_000 },
  fullyParallel: false,
  workers: 1,
  retries: 0,
  reporter: [['list']],
  use: {
    browserName: 'chromium',
    viewport: { width: 1280, height: 800 },
    deviceScaleFactor: 1,
    launchOptions: { executablePath, args: CHROMIUM_ARGS },
  },
  webServer: [
    {
      command: `npx vite build --logLevel warn && npx vite preview --host 127.0.0.1 --port ${demoPort} --strictPort --bypass-lock`,
      cwd: 'apps/demo',
      url: DEMO_URL,
      reuseExistingServer: false,
      timeout: 120_000,
    },
    {
      command:
        'npx vite build --logLevel warn --config tests/visual/harness/vite.config.ts && ' +
        `npx vite preview --config tests/visual/harness/vite.config.ts --host 127.0.0.1 --port ${harnessPort} --strictPort --bypass-lock`,
      url: HARNESS_URL,
      reuseExistingServer: false,
      timeout: 120_000,
    },
    {
      // Plain static files (the built package and HTML pages), as a course website serves them.
      command: `node tests/embed/server.mjs --port ${embedPort} --parent-port ${embedParentPort}`,
      url: `${EMBED_URL}/element.html`,
      reuseExistingServer: false,
      timeout: 30_000,
    },
  ],
});
