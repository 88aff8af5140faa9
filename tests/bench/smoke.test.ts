// Proves the benchmark runs end to end (`bench/run.mjs --quick`: 10k triangles, few repeats) and that its exact
// counts hold: identical pixels on both pages, one draw per canvas per frame, no draw while idle, no commit of the
// component tree and at most one frame per canvas per slider step, one geometry for three canvases. It does NOT
// check timing ratios, which are too noisy on a shared 2-core machine for a pass/fail test (run `npm run bench`).
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';

const root = fileURLToPath(new URL('../..', import.meta.url));
const out = join(mkdtempSync(join(tmpdir(), 'bench-smoke-')), 'results.json');

interface Summary {
  n: number;
  median: number;
}
interface Results {
  frames: Record<
    string,
    {
      component: Summary;
      baseline: Summary;
      pixelMismatches: number;
      drawsPerFrame: { component: number; baseline: number };
    }
  >;
  firstFrame: Record<string, { component: Summary; baseline: Summary }>;
  idle: { component: number; baseline: number };
  drag: Record<
    'paced' | 'fast',
    {
      componentTreeCommits: number;
      drawsPerStep: number;
      stalledSteps: number;
      valueBefore: string;
      valueAfter: string;
    }
  >;
  geometries: Record<
    string,
    { component: { rendered: number }; canvases: Record<string, { width: number; height: number }[]> }
  >;
  parse: {
    node: { name: string; jsonParse: Summary; loadMeshBytes: Summary; geometriesPerLoad: number }[];
    browser: { name: string }[];
  };
  size: { packageGzip: number };
  pageErrors: string[];
}

let results: Results;

beforeAll(() => {
  const run = spawnSync(process.execPath, ['--expose-gc', 'bench/run.mjs', '--quick', '--out', out], {
    cwd: root,
    encoding: 'utf8',
    timeout: 170_000,
  });
  if (run.status !== 0) throw new Error(`bench/run.mjs --quick failed (${run.status}):\n${run.stderr}\n${run.stdout}`);
  results = JSON.parse(readFileSync(out, 'utf8')) as Results;
}, 175_000);

describe('bench/run.mjs --quick', () => {
  it('times frames and first frames of both pages at 10k triangles, on 400×400 canvases', () => {
    const frames = results.frames['10000'];
    const first = results.firstFrame['10000'];
    expect(frames && first).toBeTruthy();
    for (const s of [frames!.component, frames!.baseline, first!.component, first!.baseline])
      expect(s.median).toBeGreaterThan(0);
    for (const canvases of Object.values(results.geometries['10000']!.canvases)) {
      expect(canvases).toEqual([
        { width: 400, height: 400 },
        { width: 400, height: 400 },
        { width: 400, height: 400 },
      ]);
    }
  });

  it('compares like with like: both pages show the same pixels and draw once per canvas per frame', () => {
    const frames = results.frames['10000']!;
    expect(frames.pixelMismatches).toBe(0);
    expect(frames.drawsPerFrame).toEqual({ component: 3, baseline: 3 });
  });

  it('draws nothing while idle', () => {
    expect(results.idle).toEqual({ ...results.idle, component: 0, baseline: 0 });
  });

  it('drags the light-x slider without a commit of the component tree, at most one frame per canvas per step', () => {
    for (const drag of [results.drag.paced, results.drag.fast]) {
      expect(drag.valueAfter).not.toBe(drag.valueBefore);
      expect(drag.componentTreeCommits).toBe(0);
      expect(drag.drawsPerStep).toBeLessThanOrEqual(3);
    }
    expect(results.drag.paced.stalledSteps).toBe(0);
  });

  it('keeps one geometry for the three canvases, and one per course-JSON load', () => {
    expect(results.geometries['10000']!.component.rendered).toBe(1);
    expect(results.parse.node[0]!.geometriesPerLoad).toBe(1);
  });

  it('measures parsing in Node and in the browser, and the dist size', () => {
    expect(results.parse.node[0]!.jsonParse.median).toBeGreaterThan(0);
    expect(results.parse.node[0]!.loadMeshBytes.median).toBeGreaterThan(0);
    expect(results.parse.browser.length).toBeGreaterThan(0);
    expect(results.size.packageGzip).toBeGreaterThan(0);
  });

  it('logs no page error on either page', () => {
    expect(results.pageErrors).toEqual([]);
  });
});
