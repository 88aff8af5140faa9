// Proves the layout maths of the PNG export (sizes, positions, gaps and label places at any pixel ratio) and the
// checks of toPNG's options. It does not draw or encode anything (the Playwright suite does).
import { describe, expect, it } from 'vitest';
import { exportLayout } from '../../packages/shading-viewports/src/export/composePng';
import { resolveExportOptions } from '../../packages/shading-viewports/src/export/exportPng';

describe('exportLayout', () => {
  it('three 320 px viewports at pixel ratio 1: side by side, 2 px apart, 964 x 320', () => {
    const layout = exportLayout(
      [
        { width: 320, height: 320 },
        { width: 320, height: 320 },
        { width: 320, height: 320 },
      ],
      1,
    );
    expect([layout.width, layout.height, layout.gap]).toEqual([964, 320, 2]);
    expect(layout.cells.map((c) => c.x)).toEqual([0, 322, 644]);
    expect(layout.cells.every((c) => c.y === 0 && c.width === 320 && c.height === 320)).toBe(true);
    // The label as on the page: 8 px from the left, 6 px from the top, 12 px type.
    expect(layout.cells.map((c) => c.label.x)).toEqual([8, 330, 652]);
    expect(layout.cells[0]!.label.fontSize).toBe(12);
    expect(layout.cells[0]!.label.y).toBeCloseTo(6 + 1.2 + 9.6, 10);
  });
  it('scales gaps and labels with the pixel ratio (canvas ratio times the export scale)', () => {
    const layout = exportLayout(
      [
        { width: 640, height: 640 },
        { width: 640, height: 640 },
      ],
      2,
    );
    expect([layout.width, layout.height, layout.gap]).toEqual([1284, 640, 4]);
    expect(layout.cells.map((c) => c.x)).toEqual([0, 644]);
    expect(layout.cells[1]!.label).toEqual({ x: 660, y: 2 * (6 + 1.2 + 9.6), fontSize: 24 });
  });
  it('rounds the gap to whole pixels and keeps the viewports top-aligned when heights differ', () => {
    const layout = exportLayout(
      [
        { width: 479, height: 480 },
        { width: 478, height: 479 },
      ],
      1.5,
    );
    expect(layout.gap).toBe(3);
    expect(layout.cells.map((c) => c.x)).toEqual([0, 482]);
    expect([layout.width, layout.height]).toEqual([960, 480]);
    expect(layout.cells.map((c) => c.y)).toEqual([0, 0]);
  });
  it('one viewport has no gap; none makes an empty picture', () => {
    expect(exportLayout([{ width: 100, height: 50 }], 1)).toMatchObject({ width: 100, height: 50, gap: 0 });
    expect(exportLayout([], 1)).toMatchObject({ width: 0, height: 0, cells: [] });
  });
});

describe('resolveExportOptions', () => {
  it('defaults to scale 1 with labels', () => {
    expect(resolveExportOptions(undefined)).toEqual({ scale: 1, labels: true });
    expect(resolveExportOptions({})).toEqual({ scale: 1, labels: true });
    expect(resolveExportOptions({ scale: 2.5, labels: false })).toEqual({ scale: 2.5, labels: false });
  });
  it('refuses bad values with a sentence', () => {
    expect(() => resolveExportOptions({ scale: 0 })).toThrow(
      'toPNG: scale must be a positive number (1 = the canvas resolution), got 0',
    );
    expect(() => resolveExportOptions({ scale: Number.NaN })).toThrow(/scale must be a positive number/);
    expect(() => resolveExportOptions({ scale: '2' })).toThrow(/got "2"/);
    expect(() => resolveExportOptions({ labels: 1 })).toThrow('toPNG: labels must be true or false, got 1');
    expect(() => resolveExportOptions(2)).toThrow(/options must be \{ scale\?, labels\? \}/);
  });
});
