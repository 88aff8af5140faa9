/**
 * The lab's style sheet, scoped under `.sv-lab`. On a wide screen (900 px and more) the edited model's pictures are on
 * the left and the editor on the right (at least half the width, resizable by the splitter between them), the other
 * models below the pictures; on a narrow one the edited model's verdict and pictures (a row that scrolls by itself)
 * come just above the editor, and nothing scrolls sideways down to 320 px.
 */
export const LAB_CSS = `
.sv-lab { box-sizing: border-box; display: grid; gap: 10px; grid-template-columns: minmax(0, 1fr); font: 14px/1.45 system-ui, sans-serif; color: #e8e8e8; background: #151515; padding: 10px; max-width: 100%; }
.sv-lab *, .sv-lab *::before, .sv-lab *::after { box-sizing: border-box; }
.sv-lab-head { min-width: 0; display: flex; flex-wrap: wrap; column-gap: 14px; align-items: baseline; }
.sv-lab-head h2 { margin: 0; font-size: 17px; line-height: 22px; }
.sv-lab-head p { margin: 0; color: #d4d4d4; }
.sv-lab-main, .sv-lab-side { min-width: 0; display: flex; flex-direction: column; gap: 8px; }
.sv-lab-slot { min-width: 0; }
.sv-lab-splitter { display: none; }
@media (max-width: 899px) {
  /* One column: the edited model, then the editor, then the other models and the scene. */
  .sv-lab-main { display: contents; }
  .sv-lab-main > * { order: 1; }
  .sv-lab-main > .sv-lab-slot-edited { order: 2; }
  .sv-lab-side { order: 3; }
  .sv-lab-main > .sv-lab-slot:not(.sv-lab-slot-edited), .sv-lab-main > .sv-lab-scene { order: 4; }
}
@media (min-width: 900px) {
  .sv-lab { column-gap: 0; grid-template-columns: minmax(0, 1fr) 14px minmax(0, var(--sv-lab-editor-share, 50%)); grid-template-areas: "head head head" "main split side"; align-items: start; }
  .sv-lab-head { grid-area: head; }
  .sv-lab-main { grid-area: main; }
  .sv-lab-side { grid-area: side; }
  .sv-lab-splitter { display: block; grid-area: split; align-self: stretch; position: relative; cursor: col-resize; touch-action: none; }
  .sv-lab-splitter::before { content: ""; position: absolute; top: 0; bottom: 0; left: 6px; width: 2px; background: #5a5a5a; }
  .sv-lab-splitter:hover::before, .sv-lab-splitter:focus-visible::before { background: #8fb8ff; width: 4px; left: 5px; }
  .sv-lab .sv-lab-source { height: max(320px, calc(100vh - 140px)); }
}
.sv-lab-splitter:focus-visible::before { background: #8fb8ff; width: 4px; left: 5px; }
  .sv-lab .sv-lab-source { height: max(320px, calc(100vh - 140px)); }
}
.sv-lab-splitter:focus-visible { outline: 2px solid #8fb8ff; outline-offset: -2px; }
.sv-lab-strip { display: flex; flex-wrap: wrap; gap: 6px; }
.sv-lab-strip button[aria-pressed="true"] { border-color: #8fb8ff; background: #1f2d45; color: #fff; }
.sv-lab-editor { display: flex; flex-direction: column; min-height: 0; }
.sv-lab-tabs { display: flex; flex-wrap: wrap; gap: 2px; }
.sv-lab-tab { font: 13px system-ui, sans-serif; padding: 4px 7px; border: 1px solid #444; border-bottom: none; border-radius: 4px 4px 0 0; background: #222; color: #cfcfcf; cursor: pointer; }
.sv-lab-tab[aria-selected="true"] { background: #1b1b1b; color: #fff; border-color: #6aa0ff; }
.sv-lab-tab-failed { color: #ff9b9b; }
.sv-lab-tab:focus-visible, .sv-lab button:focus-visible, .sv-lab select:focus-visible, .sv-lab input:focus-visible, .sv-lab summary:focus-visible { outline: 2px solid #8fb8ff; outline-offset: 1px; }
.sv-lab-pointer:focus-visible { outline: 2px solid #ffffff; outline-offset: -2px; box-shadow: inset 0 0 0 4px #000000; }
.sv-lab-source { height: 360px; border: 1px solid #444; overflow: hidden; }
.sv-lab-source .cm-editor { height: 100%; }
.sv-lab-errors { margin: 0; padding: 8px 10px; border-radius: 4px; white-space: pre-wrap; overflow-wrap: anywhere; font: 12px/1.4 ui-monospace, Menlo, Consolas, monospace; background: #3c0c0c; color: #ffe9e9; border: 1px solid #7a2020; max-height: 240px; overflow: auto; }
.sv-lab-toolbar { display: flex; flex-wrap: wrap; gap: 6px 10px; align-items: center; }
.sv-lab-toolbar select, .sv-lab-scene select { max-width: 100%; min-width: 0; }
.sv-lab button, .sv-lab select, .sv-lab input { font: 13px system-ui, sans-serif; }
.sv-lab button { padding: 4px 10px; border-radius: 4px; border: 1px solid #555; background: #2a2a2a; color: #eee; cursor: pointer; }
.sv-lab-scene { display: flex; flex-wrap: wrap; gap: 6px 14px; align-items: center; margin: 0 0 8px; }
.sv-lab-scene label { display: inline-flex; flex-wrap: wrap; gap: 4px; align-items: center; max-width: 100%; min-width: 0; }
.sv-lab-scene input[type="range"] { width: 96px; }
.sv-lab-model { margin: 0 0 6px; min-width: 0; }
.sv-lab-model-head { display: flex; flex-wrap: wrap; column-gap: 12px; align-items: baseline; margin: 0 0 4px; }
.sv-lab-model-title { font-size: 15px; margin: 0; display: flex; gap: 10px; align-items: baseline; }
.sv-lab-verdict { font-size: 13px; font-weight: 600; }
.sv-lab-verdict[data-lab-verdict="pass"] { color: #6fdc8c; }
.sv-lab-verdict[data-lab-verdict="fail"], .sv-lab-verdict[data-lab-status="error"] { color: #ff8a8a; }
.sv-lab-model-body { display: flex; flex-direction: column; gap: 8px; min-width: 0; }
.sv-lab-pictures { display: flex; gap: 8px; overflow-x: auto; scroll-snap-type: x mandatory; max-width: 100%; }
.sv-lab-pictures > .sv-lab-figure { flex: none; scroll-snap-align: start; }
@media (min-width: 900px) {
  .sv-lab-model-body { flex-direction: row; flex-wrap: wrap; align-items: flex-start; }
  .sv-lab-pictures { display: contents; }
  .sv-lab-model-body > .sv-lab-inspector { flex: 1 1 260px; max-height: 340px; overflow: auto; }
}
@media (max-width: 899px) {
  .sv-lab-inspector-hint { display: none; }
  .sv-lab-tabs { flex-wrap: nowrap; overflow-x: auto; }
  .sv-lab-tab { flex: none; }
  .sv-lab-head p { font-size: 13px; }
}
.sv-lab-figure { margin: 0; width: min-content; max-width: 100%; }
.sv-lab-figure figcaption { font-size: 12px; line-height: 16px; color: #bdbdbd; }
.sv-lab-picture { position: relative; background: #262626; max-width: 100%; }
.sv-lab-live, .sv-lab-live > * { position: absolute; inset: 0; }
.sv-lab-canvas, .sv-lab-last-good { position: absolute; inset: 0; width: 100%; height: 100%; image-rendering: pixelated; }
.sv-lab-last-good { opacity: 0.75; z-index: 2; }
.sv-lab-badge { z-index: 3; position: absolute; top: 4px; left: 4px; padding: 1px 6px; border-radius: 3px; background: #7a5a00; color: #fff; font-size: 12px; }
.sv-lab-pointer { z-index: 4; position: absolute; inset: 0; touch-action: none; cursor: crosshair; }
.sv-lab-numbers { margin: 0; font-size: 12px; color: #d4d4d4; overflow-wrap: anywhere; }
.sv-lab-diagnosis { margin: 4px 0 0; font-size: 13px; color: #ffd27a; }
.sv-lab-inspector { font: 12px/1.45 ui-monospace, Menlo, Consolas, monospace; background: #1d1d1d; border: 1px solid #3a3a3a; border-radius: 4px; padding: 8px 10px; overflow-x: auto; }
.sv-lab-inspector table { border-collapse: collapse; }
.sv-lab-inspector td, .sv-lab-inspector th { padding: 0 8px 0 0; text-align: left; vertical-align: top; }
.sv-lab-swatch { display: inline-block; width: 12px; height: 12px; border: 1px solid #888; vertical-align: -2px; margin-right: 4px; }
.sv-lab-bindings table { border-collapse: collapse; font-size: 12px; display: block; max-width: 100%; overflow-x: auto; }
.sv-lab-bindings td, .sv-lab-bindings th { padding: 2px 6px 2px 0; text-align: left; }
.sv-lab-problem { color: #ff9b9b; }
.sv-lab-marker { z-index: 3; position: absolute; width: 13px; height: 13px; margin: -6.5px 0 0 -6.5px; border: 2px solid #ffffff; border-radius: 50%; box-shadow: 0 0 0 1px #000000, inset 0 0 0 1px #000000; pointer-events: none; }
.sv-lab-marker[data-lab-marker="following"] { border-style: dashed; }
.sv-lab-legend { list-style: none; margin: 2px 0 0; padding: 0; display: flex; flex-wrap: wrap; gap: 0 8px; font-size: 11px; line-height: 16px; color: #d4d4d4; }
.sv-lab-key { display: inline-block; width: 10px; height: 10px; border: 1px solid #9a9a9a; margin-right: 3px; vertical-align: -1px; }
.sv-lab-key-left-out { background: #00005a; }
.sv-lab-clamped { color: #ffd27a; font-family: system-ui, sans-serif; }
.sv-lab-unpin { margin-left: 8px; padding: 0 6px !important; font-size: 12px !important; }
.sv-lab-visually-hidden { position: absolute; width: 1px; height: 1px; overflow: hidden; clip: rect(0 0 0 0); white-space: nowrap; }
`;
