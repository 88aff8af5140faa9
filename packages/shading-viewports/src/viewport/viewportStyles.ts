// The styles of one viewport's cell and what it lays over its picture. Each overlay is opaque, so its contrast does not
// depend on the `background` prop or on what the picture shows there (WCAG 1.4.3 for text, 2.4.7 for the focus ring).
import type { CSSProperties } from 'react';
import { ERROR_COLORS } from '../core/viewConstants';

/** The cell: a square from the column width, unless the container fixes the height. */
export const cellStyle: CSSProperties = {
  position: 'relative',
  minWidth: 0,
  minHeight: 0,
  // Square from the column width, unless the container fixes the height (then both are set and it is ignored).
  aspectRatio: '1 / 1',
  width: '100%',
  height: '100%',
  overflow: 'hidden',
  // A vertical swipe scrolls the page, as anywhere else on it; a sideways drag and a pinch come to us (the browser
  // neither pans sideways nor zooms the page over the figure).
  touchAction: 'pan-y',
  cursor: 'grab',
};

/** The canvas, at the cell's top left (its size is set in pixels by the view). */
export const canvasStyle: CSSProperties = { display: 'block', position: 'absolute', left: 0, top: 0 };

/** The colours of the focus ring: black outside, white inside, so one of them is >= 4.5:1 against any colour. */
export const FOCUS_RING_COLORS = { outer: '#000000', inner: '#ffffff' } as const;

/** The focus ring's bands, in CSS pixels each. */
export const FOCUS_RING_BAND = 2;

/**
 * The ring drawn inside the cell while its canvas has keyboard focus: the cell's `overflow: hidden` would cut an outline
 * drawn outside it. Two bands (a border and an inset shadow) make it visible on a light page, a dark picture and any
 * `background`.
 */
export const focusRingStyle: CSSProperties = {
  position: 'absolute',
  inset: 0,
  boxSizing: 'border-box',
  border: `${FOCUS_RING_BAND}px solid ${FOCUS_RING_COLORS.outer}`,
  boxShadow: `inset 0 0 0 ${FOCUS_RING_BAND}px ${FOCUS_RING_COLORS.inner}`,
  pointerEvents: 'none',
  zIndex: 2,
};

/** The model's name at the top left, on an opaque chip: light text on near black, 16:1 over any picture. */
export const labelStyle: CSSProperties = {
  position: 'absolute',
  left: 6,
  top: 5,
  padding: '1px 5px',
  borderRadius: 3,
  font: '600 12px/1.2 system-ui, sans-serif',
  color: '#f2f2f2',
  background: '#1a1a1a',
  pointerEvents: 'none',
  userSelect: 'none',
};

/** At the bottom of the picture, over as little of it as a sentence needs. */
export const noticeStyle: CSSProperties = {
  position: 'absolute',
  left: 0,
  right: 0,
  bottom: 0,
  margin: 0,
  padding: '4px 8px',
  color: '#fff3c4',
  background: '#282008',
  font: '11px/1.35 system-ui, sans-serif',
  pointerEvents: 'none',
};

/** The renderer's code could not be loaded: the sentence over the whole cell. */
export const failureStyle: CSSProperties = {
  position: 'absolute',
  inset: 0,
  margin: 0,
  padding: 12,
  color: ERROR_COLORS.text,
  background: ERROR_COLORS.background,
  font: '12px/1.4 system-ui, sans-serif',
};
