// @ts-check
// Small statistics for noisy timings: every figure is reported as min / median / p95 / max of its samples.

/** @param {number[]} values @param {number} q in [0, 1] */
export function quantile(values, q) {
  if (values.length === 0) return NaN;
  const sorted = [...values].sort((a, b) => a - b);
  const position = (sorted.length - 1) * q;
  const low = Math.floor(position);
  const high = Math.ceil(position);
  return sorted[low] + (sorted[high] - sorted[low]) * (position - low);
}

/** @param {number[]} values */
export function summary(values) {
  return {
    n: values.length,
    min: values.length ? Math.min(...values) : NaN,
    median: quantile(values, 0.5),
    p95: quantile(values, 0.95),
    max: values.length ? Math.max(...values) : NaN,
  };
}

/** Ratio of medians, component over baseline. */
export function ratioOfMedians(component, baseline) {
  return summary(component).median / summary(baseline).median;
}
