import type { CSSProperties } from 'react';
import { ERROR_COLORS } from '../core/viewConstants';
import { PANEL_WIDTH, VIEWPORT_GAP, type Arrangement } from './arrangeViewports';

/** The instance's root: the viewports, then the panel's column. */
export const rootStyle: CSSProperties = {
  display: 'flex',
  alignItems: 'stretch',
  width: '100%',
  height: '100%',
  minWidth: 0,
  boxSizing: 'border-box',
  position: 'relative',
  font: '13px/1.4 system-ui, sans-serif',
};

/** The viewports, one equal column each. */
export const viewportsStyle: CSSProperties = {
  flex: '1 1 auto',
  minWidth: 0,
  display: 'grid',
  gridAutoFlow: 'column',
  gridAutoColumns: 'minmax(0, 1fr)',
  gap: VIEWPORT_GAP,
  alignSelf: 'flex-start',
  height: '100%',
  position: 'relative',
};

/** The panel's column, laid out from the start so nothing moves when the panel appears. */
export const panelStyle: CSSProperties = { flex: `0 0 ${PANEL_WIDTH}px`, position: 'relative', minHeight: 0 };
export const panelScrollStyle: CSSProperties = {
  position: 'absolute',
  inset: 0,
  overflowY: 'auto',
  overflowAnchor: 'none',
};

/** The styles of the root, the viewports' box, each cell, the panel and its scroll box in one arrangement. */
export interface ArrangementStyles {
  root: CSSProperties;
  viewports: CSSProperties;
  cell?: CSSProperties;
  panel: CSSProperties;
  panelScroll: CSSProperties;
}

const BESIDE_STYLES: ArrangementStyles = {
  root: rootStyle,
  viewports: viewportsStyle,
  panel: panelStyle,
  panelScroll: panelScrollStyle,
};

/**
 * In rows: squares `columns` to a row, the last row centred, the panel below at its own height. The figure is as tall
 * as its squares and panel; in a container of fixed height that cannot hold them, the root scrolls within it.
 */
function rowsStyles(columns: number): ArrangementStyles {
  const width = `calc((100% - ${(columns - 1) * VIEWPORT_GAP}px) / ${columns})`;
  return {
    root: { ...rootStyle, flexDirection: 'column', overflowY: 'auto' },
    viewports: {
      position: 'relative',
      display: 'flex',
      flexWrap: 'wrap',
      justifyContent: 'center',
      gap: VIEWPORT_GAP,
      flex: '0 0 auto',
    },
    cell: { flex: `0 0 ${width}`, width, height: 'auto' },
    panel: { position: 'relative', flex: '0 0 auto', marginTop: VIEWPORT_GAP },
    panelScroll: { overflowAnchor: 'none' },
  };
}

const rowsCache = new Map<number, ArrangementStyles>();

/** The styles of an arrangement (the same objects each time, so React sees no change). */
export function arrangementStyles(arrangement: Arrangement): ArrangementStyles {
  if (arrangement.kind === 'beside') return BESIDE_STYLES;
  let styles = rowsCache.get(arrangement.columns);
  if (!styles) rowsCache.set(arrangement.columns, (styles = rowsStyles(arrangement.columns)));
  return styles;
}

/** The colours of an error box. */
export const errorBox: CSSProperties = {
  background: ERROR_COLORS.background,
  color: ERROR_COLORS.text,
  border: `1px solid ${ERROR_COLORS.border}`,
};

const overlayStyle: CSSProperties = {
  position: 'absolute',
  left: 8,
  right: 8,
  bottom: 8,
  padding: '8px 10px',
  borderRadius: 4,
  whiteSpace: 'pre-wrap',
  zIndex: 1,
};

/** A bad prop or a mesh that could not be loaded, over the viewports. */
export const alertStyle: CSSProperties = { ...overlayStyle, ...errorBox };

/** A student shader's failure, inside its viewport. */
export const shaderErrorStyle: CSSProperties = {
  position: 'absolute',
  left: 6,
  right: 6,
  top: 26,
  bottom: 6,
  margin: 0,
  padding: '6px 8px',
  overflow: 'auto',
  borderRadius: 4,
  ...errorBox,
  background: ERROR_COLORS.shaderBackground,
  font: '11px/1.35 ui-monospace, SFMono-Regular, Menlo, Consolas, monospace',
  whiteSpace: 'pre-wrap',
  overflowWrap: 'anywhere',
  cursor: 'text',
  zIndex: 1,
};

/** The loading line. */
export const statusStyle: CSSProperties = {
  ...overlayStyle,
  background: 'rgba(0, 0, 0, 0.6)',
  color: '#eee',
  pointerEvents: 'none',
};

/**
 * leva scrolls its content into view when it opens on mount (`scrollIntoView` in its toggle), which in our scroll box
 * hides the panel's title bar, and with it the collapse chevron. Until the user touches the panel, keep it at the top.
 */
export function keepPanelAtTopUntilUsed(box: HTMLDivElement | null) {
  if (!box) return;
  let used = false;
  const markUsed = () => (used = true);
  for (const type of ['wheel', 'pointerdown', 'keydown', 'touchstart'])
    box.addEventListener(type, markUsed, { passive: true, once: true });
  box.addEventListener('scroll', () => {
    if (!used && box.scrollTop !== 0) box.scrollTop = 0;
  });
}
