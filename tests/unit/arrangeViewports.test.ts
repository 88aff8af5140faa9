// Proves the narrow-container rule in numbers: side by side only while each of n viewports gets 160 px beside the
// 280 px panel (2 px gaps), otherwise rows of as many 160 px squares as fit, at least one. It does not lay out DOM
// (tests/visual/layout.spec.ts measures the boxes in a browser).
import { describe, expect, it } from 'vitest';
import { arrangeViewports } from '../../packages/shading-viewports/src/layout/arrangeViewports';

/** The widest row of `columns` squares of 160 px with 2 px gaps, written out. */
const rowOf = (columns: number) => columns * 160 + (columns - 1) * 2;

describe('arrangeViewports', () => {
  it('keeps three viewports beside the panel down to 3 × 160 + 2 gaps + 280 = 764 px', () => {
    expect(arrangeViewports(1100, 3, true)).toEqual({ kind: 'beside' });
    expect(arrangeViewports(764, 3, true)).toEqual({ kind: 'beside' });
    expect(arrangeViewports(763.9, 3, true)).toEqual({ kind: 'rows', columns: 3 });
  });

  it('without a panel, side by side down to 3 × 160 + 2 gaps = 484 px', () => {
    expect(arrangeViewports(rowOf(3), 3, false)).toEqual({ kind: 'beside' });
    expect(arrangeViewports(rowOf(3) - 1, 3, false)).toEqual({ kind: 'rows', columns: 2 });
  });

  it('puts as many 160 px squares in a row as fit, and one when none does', () => {
    expect(arrangeViewports(390, 3, true)).toEqual({ kind: 'rows', columns: 2 });
    expect(arrangeViewports(rowOf(2), 3, true)).toEqual({ kind: 'rows', columns: 2 });
    expect(arrangeViewports(rowOf(2) - 1, 3, true)).toEqual({ kind: 'rows', columns: 1 });
    expect(arrangeViewports(100, 3, true)).toEqual({ kind: 'rows', columns: 1 });
  });

  it('counts the instance’s own models', () => {
    expect(arrangeViewports(390, 2, false)).toEqual({ kind: 'beside' });
    expect(arrangeViewports(rowOf(2) + 280, 2, true)).toEqual({ kind: 'beside' });
    expect(arrangeViewports(rowOf(2) + 279, 2, true)).toEqual({ kind: 'rows', columns: 2 });
    expect(arrangeViewports(300, 1, true)).toEqual({ kind: 'rows', columns: 1 });
    expect(arrangeViewports(440, 1, true)).toEqual({ kind: 'beside' });
  });
});
