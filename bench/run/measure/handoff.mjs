// @ts-check
// The hand-off of one viewport's frame to a visible 2D canvas (handoff.html).
import { summary } from '../../lib/stats.mjs';
import { PLAN, log, results } from '../setup.mjs';

/**
 * The hand-off of a frame to a visible 2D canvas, per viewport (bench/pages/src/handoff.ts): render + drawImage +
 * read-back of the 2D canvas against render + read-back of the shared WebGL canvas, and against a WebGL canvas of the
 * viewport's own; medians over many frames.
 */
export async function measureHandoff(page) {
  await page.open('handoff.html');
  const samples = await page.evaluate((o) => window.handoffBench.run(o), PLAN.handoff);
  const handoffs = samples.map((s) => {
    const own = summary(s.own);
    const shared = summary(s.shared);
    const handoff = summary(s.handoff);
    return {
      size: s.size,
      sharedSize: s.sharedSize,
      triangles: PLAN.handoff.triangles,
      own,
      shared,
      handoff,
      costPerViewportMs: handoff.median - shared.median,
      ratio: handoff.median / shared.median,
      ratioToOwnCanvas: handoff.median / own.median,
      pixelMismatches: s.pixelMismatches,
      samples: { own: s.own, shared: s.shared, handoff: s.handoff },
    };
  });
  results.handoff = handoffs;
  for (const h of handoffs)
    log(
      `hand-off ${h.size} px: ${h.handoff.median.toFixed(1)} vs ${h.shared.median.toFixed(1)} ms (own canvas ${h.own.median.toFixed(1)})`,
    );
}
