import type { CSSProperties } from 'react';

/**
 * The panel's colours, measured against WCAG 2.1 AA (tests/visual/panelA11y.spec.ts): text at least 4.5:1 on the rows
 * and on the inputs, control edges and slider tracks at least 3:1 on the rows.
 */
export const PANEL_COLOURS = {
  /** The rows' background (leva's elevation2). */
  row: '#181c20',
  /** The inputs' background (elevation3). */
  input: '#373c4b',
  /** Edges of controls and the slider track (elevation1): 5.37:1 on the rows, 3.44:1 on the inputs. */
  edge: '#8a90a0',
  /** Labels and values (highlight2): 10.66:1 on the rows, 6.84:1 on the inputs. */
  text: '#c8ccd6',
  /** The title bar's background. */
  title: '#292d39',
  /** Buttons, checked boxes, the slider's thumb (accent2): white on it 5.30:1, itself 3.24:1 on the rows. */
  accent: '#2468d0',
  /** The focus ring: 12.38:1 on the rows, 9.93:1 on the title bar, 3.83:1 on a button. */
  focus: '#ffd84a',
};

/** leva's `theme`: its colour tokens, and number inputs wide enough for their values under text spacing. */
export const panelTheme = {
  colors: {
    elevation1: PANEL_COLOURS.edge,
    elevation2: PANEL_COLOURS.row,
    elevation3: PANEL_COLOURS.input,
    accent1: '#1a56b0',
    accent2: PANEL_COLOURS.accent,
    accent3: '#1d5fc2',
    highlight1: PANEL_COLOURS.edge,
    highlight2: PANEL_COLOURS.text,
    highlight3: '#ffffff',
    folderWidgetColor: PANEL_COLOURS.text,
    folderTextColor: '#ffffff',
  },
  // Narrower inputs than leva's default leave room for labels such as "light color".
  sizes: { controlWidth: '150px', numberInputMinWidth: '52px' },
};

/** The props every leva panel of the instance takes: its title bar is the panel's own button (ShadingPanel). */
export const LEVA_PANEL_PROPS = { fill: true, flat: true, titleBar: false, theme: panelTheme } as const;

/** Text for screen readers only (still part of an accessible name). */
export const VISUALLY_HIDDEN: CSSProperties = {
  position: 'absolute',
  width: 1,
  height: 1,
  overflow: 'hidden',
  clipPath: 'inset(50%)',
  whiteSpace: 'nowrap',
};

/** The class of the panel's group, which the rules below are scoped to. */
export const PANEL_CLASS = 'svp';

const ring = `2px solid ${PANEL_COLOURS.focus}`;

/**
 * What leva's theme cannot say (leva's class names are hashes, so the rules go by structure: a number input's slider is
 * the element before its input's box, the track its first child, the thumb its last; a colour's swatch is empty): the panel's own buttons, a focus ring on every control (leva hides the real checkbox
 * and select under a drawn one, so the ring goes on the drawn one), edges that forced-colours mode keeps (it drops
 * leva's box-shadow edges and backgrounds), and labels that may wrap under the WCAG text-spacing overrides.
 */
export const PANEL_CSS = `
.svp { background: ${PANEL_COLOURS.row}; font: 11px ui-monospace, SFMono-Regular, Menlo, 'Roboto Mono', monospace; }
.svp-title, .svp-folder {
  display: flex; align-items: center; gap: 8px; width: 100%; margin: 0; border: 0; padding: 0 10px;
  font: inherit; text-align: left; cursor: pointer; color: #ffffff;
}
.svp-title { min-height: 39px; background: ${PANEL_COLOURS.title}; font-weight: 600; }
.svp-folder { min-height: 24px; background: ${PANEL_COLOURS.row}; border-top: 1px solid ${PANEL_COLOURS.title}; }
.svp-chevron { flex: none; transition: transform 150ms; }
.svp [aria-expanded='false'] > .svp-chevron { transform: rotate(-90deg); }
.svp :focus-visible { outline: ${ring}; outline-offset: 1px; }
.svp-title:focus-visible, .svp-folder:focus-visible { outline-offset: -3px; }
.svp input[type='checkbox']:focus-visible, .svp select:focus-visible { outline: none; }
.svp input[type='checkbox']:focus-visible + label, .svp select:focus-visible + div,
.svp div:has(> input:not([type='checkbox']):focus-visible) { outline: ${ring}; outline-offset: 1px; }
.svp div:has(> input:not([type='checkbox'])) > input:focus-visible { outline: none; }
.svp input[type='checkbox'] + label, .svp select + div, .svp div:has(> input:not([type='checkbox'])) {
  box-shadow: inset 0 0 0 1px ${PANEL_COLOURS.edge};
}
.svp label { white-space: normal; overflow-wrap: anywhere; }
.svp select + div { height: auto; min-height: 24px; padding-right: 24px; overflow-wrap: anywhere; }
@media (forced-colors: active) {
  .svp-title, .svp-folder { border: 1px solid ButtonText; }
  .svp input[type='checkbox'] + label, .svp select + div, .svp div:has(> input:not([type='checkbox'])) {
    border: 1px solid CanvasText;
  }
  .svp input[type='checkbox']:checked + label { background: Highlight; forced-color-adjust: none; }
  .svp input[type='checkbox']:checked + label > svg { stroke: HighlightText; }
  .svp button { border: 1px solid ButtonText; }
  .svp div:empty:has(+ div > input) { forced-color-adjust: none; border: 1px solid CanvasText; }
  .svp div:not(:empty):has(+ div > input) { forced-color-adjust: none; }
  .svp div:has(+ div > input) > div:first-child { background: CanvasText; }
  .svp div:has(+ div > input) > div:first-child > div { background: Highlight; }
  .svp div:has(+ div > input) > div:last-child { background: Highlight; box-shadow: 0 0 0 2px Canvas; }
  .svp :focus-visible, .svp input[type='checkbox']:focus-visible + label, .svp select:focus-visible + div,
  .svp div:has(> input:not([type='checkbox']):focus-visible) { outline-color: Highlight; }
}
`;
