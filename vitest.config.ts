import { defineConfig } from 'vitest/config';

// Unit tests: math and data in Node. Pixels are tested in a real browser by Playwright (tests/visual).
export default defineConfig({
  test: {
    include: ['tests/unit/**/*.test.ts', 'tests/package/**/*.test.{ts,tsx}', 'tests/cli/**/*.test.ts'],
    environment: 'node',
    testTimeout: 60_000,
  },
});
