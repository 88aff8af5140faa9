import type { CSSProperties } from 'react';
import { ERROR_COLORS } from '../core/viewConstants';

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
  gap: 2,
  alignSelf: 'flex-start',
  height: '100%',
  position: 'relative',
};

/** The panel's column, laid out from the start so nothing moves when the panel appears. */
export const panelStyle: CSSProperties = { flex: '0 0 280px', position: 'relative', minHeight: 0 };
export const panelScrollStyle: CSSProperties = { position: 'absolute', inset: 0, overflowY: 'auto', overflowAnchor: 'none' };

/** The colours of an error box. */
export const errorBox: CSSProperties = { background: ERROR_COLORS.background, color: ERROR_COLORS.text, border: `1px solid ${ERROR_COLORS.border}` };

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
export const statusStyle: CSSProperties = { ...overlayStyle, background: 'rgba(0, 0, 0, 0.6)', color: '#eee', pointerEvents: 'none' };

/**
 * leva scrolls its content into view when it opens on mount (`scrollIntoView` in its toggle), which in our scroll box
 * hides the panel's title bar, and with it the collapse chevron. Until the user touches the panel, keep it at the top.
 */
export function keepPanelAtTopUntilUsed(box: HTMLDivElement | null) {
  if (!box) return;
  let used = false;
  const markUsed = () => (used = true);
  for (const type of ['wheel', 'pointerdown', 'keydown', 'touchstart']) box.addEventListener(type, markUsed, { passive: true, once: true });
  box.addEventListener('scroll', () => {
    if (!used && box.scrollTop !== 0) box.scrollTop = 0;
  });
}
