/** The narrowest a viewport is ever shown, in CSS pixels (unless the container itself is narrower). */
export const MIN_VIEWPORT_WIDTH = 160;

/** The panel's column beside the pictures, in CSS pixels. */
export const PANEL_WIDTH = 280;

/** The gap between viewports, in CSS pixels. */
export const VIEWPORT_GAP = 2;

/**
 * How an instance lays out its viewports and panel: `beside`, all viewports in one row with the panel's column to
 * their right (the wide layout); or `rows`, squares `columns` to a row (the last row centred), with the panel below.
 */
export type Arrangement = { kind: 'beside' } | { kind: 'rows'; columns: number };

/** The wide layout, also the one before the container is measured (on the server, say). */
export const BESIDE: Arrangement = { kind: 'beside' };

/**
 * The arrangement for a container `width` CSS pixels wide: side by side while every viewport gets at least
 * MIN_VIEWPORT_WIDTH beside the panel's column; otherwise rows of as many squares of at least MIN_VIEWPORT_WIDTH as
 * fit (one per row when not even one fits), with the panel below them.
 */
export function arrangeViewports(width: number, count: number, withPanel: boolean): Arrangement {
  const n = Math.max(1, count);
  const fits = (columns: number, reserved: number) =>
    (width - reserved - (columns - 1) * VIEWPORT_GAP) / columns >= MIN_VIEWPORT_WIDTH;
  if (fits(n, withPanel ? PANEL_WIDTH : 0)) return BESIDE;
  let columns = n;
  while (columns > 1 && !fits(columns, 0)) columns--;
  return { kind: 'rows', columns };
}

/** Whether two arrangements are the same. */
export function sameArrangement(a: Arrangement, b: Arrangement): boolean {
  return a.kind === b.kind && (a.kind === 'beside' || a.columns === (b as { columns: number }).columns);
}
