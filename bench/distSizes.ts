// Size of what users download: the package's dist JavaScript, gzipped, peers not included (they are imports in the
// build, not bundled), and the standalone custom-element bundle once the build makes one. Shared by bench/run.mjs
// and tests/bench/size.test.ts.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';

/** Budgets in bytes of gzip (level 9); the size test fails above budget × (1 + SIZE_TOLERANCE). */
export const SIZE_BUDGETS = { package: 20_000, standalone: 450_000 } as const;

/** How far over budget the size test tolerates before failing. */
export const SIZE_TOLERANCE = 0.1;

/** The standalone bundle's file name in dist/. */
export const STANDALONE_FILE = 'shading-viewports.standalone.js';

/** One file of dist/ and whether it counts toward the package budget. */
export interface DistFile {
  file: string;
  bytes: number;
  gzip: number;
  counted: boolean;
  /** Why a file does not count. */
  note?: string;
}

/** The sizes of one build. */
export interface DistSizes {
  files: DistFile[];
  /** gzip bytes of the counted files, each gzipped on its own (as a server sends them). */
  packageGzip: number;
  /** gzip bytes of index.js alone: what an app loads before any lazy chunk. */
  entryGzip: number;
  /** gzip bytes of the standalone bundle, or null when dist/ has none yet. */
  standaloneGzip: number | null;
}

function gzipBytes(data: Buffer): number {
  return gzipSync(data, { level: 9 }).byteLength;
}

/**
 * Measures dist/: every .js file except source maps counts, except the lazily loaded teapot chunk (the built-in
 * teapot's data, fetched only when a user asks for "teapot") and the standalone bundle (its own budget).
 */
export function measureDist(distDir: string): DistSizes {
  if (!existsSync(join(distDir, 'index.js'))) throw new Error(`${distDir}/index.js is missing: run \`npm run build\` first`);
  const files: DistFile[] = [];
  let standaloneGzip: number | null = null;
  for (const file of readdirSync(distDir).filter((f) => f.endsWith('.js')).sort()) {
    const data = readFileSync(join(distDir, file));
    const entry: DistFile = { file, bytes: data.byteLength, gzip: gzipBytes(data), counted: true };
    if (/^teapot-[\w-]+\.js$/.test(file)) {
      entry.counted = false;
      entry.note = 'lazily loaded teapot data';
    } else if (file === STANDALONE_FILE) {
      entry.counted = false;
      entry.note = 'standalone bundle (own budget)';
      standaloneGzip = entry.gzip;
    }
    files.push(entry);
  }
  const packageGzip = files.filter((f) => f.counted).reduce((sum, f) => sum + f.gzip, 0);
  const entryGzip = files.find((f) => f.file === 'index.js')?.gzip ?? 0;
  return { files, packageGzip, entryGzip, standaloneGzip };
}
