import { defineConfig } from 'vitest/config';

// The cross-browser spec: Firefox ESR and WebKitGTK from Debian, driven from Node (npm run test:browsers, under xvfb-run).
export default defineConfig({
  test: {
    include: ['tests/crossBrowser/**/*.test.ts'],
    environment: 'node',
    testTimeout: 120_000,
    hookTimeout: 60_000,
    fileParallelism: false,
  },
});
