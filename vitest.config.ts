import { configDefaults, defineConfig } from 'vitest/config';

// The test files that need the packed package: packedTarball.globalSetup.ts packs it once for them, and only when one
// of them is in the run.
const PACKED = ['tests/cli/courseFolder.test.ts', 'tests/package/hygiene.test.ts'];

// Unit tests: math and data in Node. Pixels are tested in a real browser by Playwright (tests/visual).
export default defineConfig({
  test: {
    environment: 'node',
    testTimeout: 60_000,
    // Two files at once (vitest's default is one fewer than the cores: one, here): the slow files mostly wait on the
    // browser, npm and publint, which run in processes of their own.
    maxWorkers: 2,
    projects: [
      {
        extends: true,
        // "packed" sorts before "unit": its slow files start first.
        test: { name: 'packed', include: PACKED, globalSetup: ['tests/package/packedTarball.globalSetup.ts'] },
      },
      {
        extends: true,
        test: {
          name: 'unit',
          include: ['tests/unit/**/*.test.ts', 'tests/package/**/*.test.{ts,tsx}', 'tests/cli/**/*.test.ts'],
          exclude: [...configDefaults.exclude, ...PACKED],
        },
      },
    ],
  },
});
