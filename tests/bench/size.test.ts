// Proves the built package stays within its download budgets, failing only beyond 10 % over: the gzip of what the
// main entry loads up front (the entry and its static imports; peers are imports, not bundled; the chunks loaded on
// first use are listed in the message — see bench/distSizes.ts), and the standalone element bundle once it is built. It reads the dist that
// `npm run build` made; it does NOT build, and says nothing about speed (see bench/run.mjs).
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { measureDist, SIZE_BUDGETS, SIZE_TOLERANCE } from '../../bench/distSizes';

const dist = fileURLToPath(new URL('../../packages/shading-viewports/dist', import.meta.url));
const sizes = measureDist(dist);
const kB = (bytes: number) => `${(bytes / 1000).toFixed(2)} kB`;
const listing = sizes.files
  .map((f) => `  ${f.file} (${f.loaded}): ${kB(f.gzip)} gzip${f.counted ? '' : ` (not counted: ${f.note})`}`)
  .join('\n');

describe('dist size budgets', () => {
  it(`main entry up front ≤ ${kB(SIZE_BUDGETS.package)} gzip (fails above ${kB(SIZE_BUDGETS.package * (1 + SIZE_TOLERANCE))})`, () => {
    expect(
      sizes.upFrontGzip,
      `up front ${kB(sizes.upFrontGzip)}, everything ${kB(sizes.packageGzip)}:\n${listing}`,
    ).toBeLessThanOrEqual(SIZE_BUDGETS.package * (1 + SIZE_TOLERANCE));
  });

  it.skipIf(sizes.standaloneGzip === null)(
    `standalone element bundle ≤ ${kB(SIZE_BUDGETS.standalone)} gzip (fails above ${kB(SIZE_BUDGETS.standalone * (1 + SIZE_TOLERANCE))})`,
    () => {
      expect(sizes.standaloneGzip ?? 0).toBeLessThanOrEqual(SIZE_BUDGETS.standalone * (1 + SIZE_TOLERANCE));
    },
  );
});
