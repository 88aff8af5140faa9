import { defineConfig } from '@playwright/test';
import base from '../../playwright.config';
// The suite's config with the harness server already running (started by hand on SV_HARNESS_PORT).
export default defineConfig({ ...base, testDir: '../visual', webServer: undefined });
