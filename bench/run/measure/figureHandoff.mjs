// @ts-check
// The hand-off of a three-view figure's frame, in three ways (figureHandoff.html).
import { summary } from '../../lib/stats.mjs';
import { PLAN, log, results } from '../setup.mjs';

/**
 * The hand-off of a three-view figure's frame (bench/pages/src/figureHandoff.ts): a WebGL canvas per view (as the
 * baseline), one context copying into 2D canvases, one OffscreenCanvas transferring its frames; medians of blocks.
 */
export async function measureFigureHandoff(page) {
  await page.open('handoff.html');
  results.figureHandoff = [];
  for (const plan of PLAN.figureHandoff) {
    const s = await page.evaluate((o) => window.figureHandoffBench.run(o), plan);
    const own = summary(s.samples.own);
    const copy = summary(s.samples.copy);
    const transfer = summary(s.samples.transfer);
    results.figureHandoff.push({
      triangles: s.triangles,
      size: s.size,
      own,
      copy,
      transfer,
      copyRatio: copy.median / own.median,
      transferRatio: transfer.median / own.median,
      pixelMismatches: s.pixelMismatches,
      samples: s.samples,
    });
    log(
      `figure hand-off ${s.triangles} triangles, ${s.size} px: own ${own.median.toFixed(1)}, copy ${copy.median.toFixed(1)}, transfer ${transfer.median.toFixed(1)} ms`,
    );
  }
}
