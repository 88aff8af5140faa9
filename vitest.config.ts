import { configDefaults, defineConfig } from 'vitest/config';

// The test files that grade in the course folder (the packed package installed with three and playwright):
// courseFolder.globalSetup.ts makes it once for them, and only when one of them is in the run. Four files, so that two
// of them can grade side by side.
const COURSE = [
  'tests/cli/courseFolder.test.ts',
  'tests/cli/courseRecipes.test.ts',
  'tests/cli/courseMistakes.test.ts',
  'tests/cli/courseRobust.test.ts',
];
// The test files that read the packed package's tarball: packedTarball.globalSetup.ts packs it for them (or takes the
// kept one that is up to date), and only when one of them is in the run.
const PACKED = ['tests/package/hygiene.test.ts'];

// Unit tests: math and data in Node. Pixels are tested in a real browser by Playwright (tests/visual).
export default defineConfig({
  test: {
    environment: 'node',
    testTimeout: 60_000,
    // Two files at once (vitest's default is one fewer than the cores: one, here): the slow files mostly wait on
    // processes of their own (Chromium, npm, attw).
    maxWorkers: 2,
    projects: [
      // Projects are queued by name: "course" and "packed", the slow files, start first.
      {
        extends: true,
        test: { name: 'course', include: COURSE, globalSetup: ['tests/cli/courseFolder.globalSetup.ts'] },
      },
      {
        extends: true,
        test: { name: 'packed', include: PACKED, globalSetup: ['tests/package/packedTarball.globalSetup.ts'] },
      },
      {
        extends: true,
        test: {
          name: 'unit',
          include: ['tests/unit/**/*.test.ts', 'tests/package/**/*.test.{ts,tsx}', 'tests/cli/**/*.test.ts'],
          exclude: [...configDefaults.exclude, ...COURSE, ...PACKED],
        },
      },
    ],
  },
});
