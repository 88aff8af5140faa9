/**
 * The lab's style sheet, scoped under `.sv-lab`: pictures and editor side by side on a wide screen, the pictures above
 * the editor on a narrow one (a phone at 390 px scrolls down, never sideways).
 */
export const LAB_CSS = `
.sv-lab { box-sizing: border-box; display: grid; gap: 14px; grid-template-columns: minmax(0, 1fr); grid-template-areas: "pictures" "editor"; font: 14px/1.45 system-ui, sans-serif; color: #e8e8e8; background: #151515; padding: 10px; max-width: 100%; }
.sv-lab *, .sv-lab *::before, .sv-lab *::after { box-sizing: border-box; }
@media (min-width: 1340px) { .sv-lab { grid-template-columns: minmax(360px, 1fr) auto; grid-template-areas: "editor pictures"; } }
.sv-lab-main { grid-area: pictures; min-width: 0; }
.sv-lab-side { grid-area: editor; min-width: 0; display: flex; flex-direction: column; gap: 10px; }
.sv-lab-editor { display: flex; flex-direction: column; min-height: 0; }
.sv-lab-tabs { display: flex; flex-wrap: wrap; gap: 2px; }
.sv-lab-tab { font: 13px system-ui, sans-serif; padding: 5px 9px; border: 1px solid #444; border-bottom: none; border-radius: 4px 4px 0 0; background: #222; color: #cfcfcf; cursor: pointer; }
.sv-lab-tab[aria-selected="true"] { background: #1b1b1b; color: #fff; border-color: #6aa0ff; }
.sv-lab-tab-failed { color: #ff9b9b; }
.sv-lab-tab:focus-visible, .sv-lab button:focus-visible, .sv-lab select:focus-visible, .sv-lab input:focus-visible, .sv-lab-pointer:focus-visible { outline: 2px solid #6aa0ff; outline-offset: 1px; }
.sv-lab-source { height: 460px; border: 1px solid #444; overflow: hidden; }
.sv-lab-source .cm-editor { height: 100%; }
.sv-lab-errors { margin: 0; padding: 8px 10px; border-radius: 4px; white-space: pre-wrap; overflow-wrap: anywhere; font: 12px/1.4 ui-monospace, Menlo, Consolas, monospace; background: #3c0c0c; color: #ffe9e9; border: 1px solid #7a2020; max-height: 240px; overflow: auto; }
.sv-lab-toolbar { display: flex; flex-wrap: wrap; gap: 6px 10px; align-items: center; }
.sv-lab-toolbar select { max-width: 100%; }
.sv-lab button, .sv-lab select, .sv-lab input { font: 13px system-ui, sans-serif; }
.sv-lab button { padding: 4px 10px; border-radius: 4px; border: 1px solid #555; background: #2a2a2a; color: #eee; cursor: pointer; }
.sv-lab-scene { display: flex; flex-wrap: wrap; gap: 6px 14px; align-items: center; margin: 0 0 8px; }
.sv-lab-scene label { display: inline-flex; gap: 4px; align-items: center; }
.sv-lab-scene input[type="range"] { width: 96px; }
.sv-lab-model { margin: 0 0 14px; }
.sv-lab-model-title { font-size: 15px; margin: 0 0 4px; display: flex; gap: 10px; align-items: baseline; }
.sv-lab-verdict { font-size: 13px; font-weight: 600; }
.sv-lab-verdict[data-lab-verdict="pass"] { color: #6fdc8c; }
.sv-lab-verdict[data-lab-verdict="fail"], .sv-lab-verdict[data-lab-status="error"] { color: #ff8a8a; }
.sv-lab-pictures { display: flex; flex-wrap: wrap; gap: 8px; }
@media (min-width: 1340px) { .sv-lab-pictures { flex-wrap: nowrap; } }
.sv-lab-figure { margin: 0; max-width: 100%; }
.sv-lab-figure figcaption { font-size: 12px; color: #a8a8a8; }
.sv-lab-picture { position: relative; background: #262626; max-width: 100%; }
.sv-lab-live, .sv-lab-live > * { position: absolute; inset: 0; }
.sv-lab-canvas, .sv-lab-last-good { position: absolute; inset: 0; width: 100%; height: 100%; image-rendering: pixelated; }
.sv-lab-last-good { opacity: 0.75; z-index: 2; }
.sv-lab-badge { z-index: 3; position: absolute; top: 4px; left: 4px; padding: 1px 6px; border-radius: 3px; background: #7a5a00; color: #fff; font-size: 12px; }
.sv-lab-pointer { z-index: 4; position: absolute; inset: 0; touch-action: none; cursor: crosshair; }
.sv-lab-numbers { margin: 4px 0 0; font-size: 12px; color: #cfcfcf; overflow-wrap: anywhere; }
.sv-lab-diagnosis { margin: 4px 0 0; font-size: 13px; color: #ffd27a; }
.sv-lab-inspector { font: 12px/1.45 ui-monospace, Menlo, Consolas, monospace; background: #1d1d1d; border: 1px solid #3a3a3a; border-radius: 4px; padding: 8px 10px; overflow-x: auto; }
.sv-lab-inspector table { border-collapse: collapse; }
.sv-lab-inspector td, .sv-lab-inspector th { padding: 0 8px 0 0; text-align: left; vertical-align: top; }
.sv-lab-swatch { display: inline-block; width: 12px; height: 12px; border: 1px solid #888; vertical-align: -2px; margin-right: 4px; }
.sv-lab-bindings table { border-collapse: collapse; font-size: 12px; }
.sv-lab-bindings td, .sv-lab-bindings th { padding: 2px 6px 2px 0; text-align: left; }
.sv-lab-problem { color: #ff9b9b; }
.sv-lab-visually-hidden { position: absolute; width: 1px; height: 1px; overflow: hidden; clip: rect(0 0 0 0); white-space: nowrap; }
`;
