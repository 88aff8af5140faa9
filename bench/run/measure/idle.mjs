// @ts-check
// Draws while nothing changes.
import { PLAN, TARGETS, results } from '../setup.mjs';

export async function measureIdle(pages) {
  const [component, baseline] = await Promise.all(
    ['component', 'baseline'].map((kind) => pages[kind].evaluate((ms) => window.bench.idle(ms), PLAN.idleMs)),
  );
  results.idle = {
    ms: PLAN.idleMs,
    component,
    baseline,
    target: TARGETS.idleDraws,
    pass: component <= TARGETS.idleDraws,
  };
}
