// @ts-check
// Redraws after a prop change (the light stepped), the component against the baseline; and the ratio of two figures.
import { summary } from '../../lib/stats.mjs';
import { TARGETS, log, results } from '../setup.mjs';

/**
 * Redraws after a prop change, as a user sees them: the component's root rendered again with a new `light` prop, the
 * baseline's uniform written and its three canvases drawn in the same task; both timed to `data-ready` and the
 * read-back of every canvas. Both pages get the same light positions in the same order, so their pixels agree.
 */
export async function measurePropFrames(pages, size) {
  const key = String(size.triangles);
  let step = 0;
  for (let i = 0; i < size.warmFrames; i++, step++) {
    for (const kind of ['component', 'baseline']) await pages[kind].evaluate((s) => window.bench.propFrame(s), step);
  }
  for (const kind of ['component', 'baseline']) await pages[kind].evaluate(() => window.bench.resetCounters());
  /** @type {Record<'component' | 'baseline', { ms: number; waitMs: number; readMs: number }[]>} */
  const frames = { component: [], baseline: [] };
  let pixelMismatches = 0;
  for (let i = 0; i < size.frames; i++, step++) {
    const order = i % 2 === 0 ? ['component', 'baseline'] : ['baseline', 'component'];
    const pair = {};
    for (const kind of order) pair[kind] = await pages[kind].evaluate((s) => window.bench.propFrame(s), step);
    for (const kind of order) frames[kind].push(pair[kind]);
    if (JSON.stringify(pair.component.pixels) !== JSON.stringify(pair.baseline.pixels)) pixelMismatches++;
  }
  const draws = {};
  for (const kind of ['component', 'baseline'])
    draws[kind] = (await pages[kind].evaluate(() => window.bench.counters())).webgl.draws;
  const ms = (kind) => frames[kind].map((f) => f.ms);
  results.propFrames[key] = {
    prop: 'light',
    ...compare(ms('component'), ms('baseline'), TARGETS.propFrameRatio),
    waitForFrameMs: {
      component: summary(frames.component.map((f) => f.waitMs)),
      baseline: summary(frames.baseline.map((f) => f.waitMs)),
    },
    readBackMs: {
      component: summary(frames.component.map((f) => f.readMs)),
      baseline: summary(frames.baseline.map((f) => f.readMs)),
    },
    drawsPerFrame: { component: draws.component / size.frames, baseline: draws.baseline / size.frames },
    pixelMismatches,
  };
  log(
    `${key} triangles: prop-change redraw median ${results.propFrames[key].component.median.toFixed(1)} vs ${results.propFrames[key].baseline.median.toFixed(1)} ms`,
  );
}

/** Ratio of medians (the figure with the target), and the median of pairwise ratios (robust to slow drift). */
export function compare(component, baseline, target) {
  const c = summary(component);
  const b = summary(baseline);
  const ratio = c.median / b.median;
  const pairs = component.slice(0, baseline.length).map((v, i) => v / baseline[i]);
  return {
    component: c,
    baseline: b,
    ratio,
    pairedRatio: summary(pairs),
    target,
    pass: ratio <= target,
    samples: { component, baseline },
  };
}
