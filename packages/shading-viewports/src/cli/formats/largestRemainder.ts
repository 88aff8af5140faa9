/**
 * `values` rounded to whole multiples of `unit` (default 0.01) so that they sum to `total` rounded to the unit exactly:
 * each value's whole units, and the units left over one each to the values with the largest remainders (the first of
 * equal ones). Three shares of 2 points give 0.67, 0.67, 0.66.
 */
export function largestRemainder(values: readonly number[], total: number, unit = 0.01): number[] {
  const scale = Math.round(1 / unit);
  // A value a hair under a whole unit (2.9999999999 from a sum of thirds) is that unit.
  const units = values.map((value) => Math.max(0, value * scale));
  const whole = units.map((u) => Math.floor(u + 1e-9));
  let left = Math.round(total * scale) - whole.reduce((sum, w) => sum + w, 0);
  // Remainders equal but for floating-point noise (2/3 and 5/3 of a point) are equal: the first gets the unit.
  const order = units
    .map((u, i) => ({ i, rest: u - (whole[i] as number) }))
    .sort((a, b) => (Math.abs(b.rest - a.rest) > 1e-9 ? b.rest - a.rest : a.i - b.i));
  for (const { i } of order) {
    if (left <= 0) break;
    whole[i] = (whole[i] as number) + 1;
    left--;
  }
  return whole.map((w) => w / scale);
}

/** `x` rounded to hundredths, as every format writes points. */
export const hundredths = (x: number): number => Math.round(x * 100) / 100;
