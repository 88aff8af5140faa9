// @ts-check
// How the report writes numbers.

export const fmt = (v, digits = 1) =>
  v === null || v === undefined || Number.isNaN(v) ? '–' : Number(v).toFixed(digits);

export const spread = (s) => `${fmt(s.min)} / ${fmt(s.median)} / ${fmt(s.p95)} / ${fmt(s.max)}`;

export const kB = (bytes) => (bytes === null ? '–' : `${(bytes / 1000).toFixed(1)} kB`);

export const MB = (bytes) => (bytes === null ? '–' : `${(bytes / 1e6).toFixed(1)} MB`);

export const label = (n) => (Number(n) >= 1e6 ? `${Number(n) / 1e6}M` : `${Number(n) / 1e3}k`);
