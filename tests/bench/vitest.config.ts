import { defineConfig } from 'vitest/config';

// The benchmark's tests: the size budgets (reads the built dist) and a quick smoke run of bench/run.mjs in Chromium.
export default defineConfig({
  test: {
    include: ['tests/bench/**/*.test.ts'],
    environment: 'node',
    testTimeout: 180_000,
    fileParallelism: false,
  },
});
