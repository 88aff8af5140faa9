// `shading-viewports/anywidget` (dist/anywidget.js): one ES module with React, three, r3f and leva inside, for a
// Jupyter widget's `_esm` (anywidget: JupyterLab, VS Code, Colab, MyST's {anywidget} directive). Importing it defines
// nothing; anywidget calls `render` for each view.
import { render } from './render';

export { render };
export type { AnyModelLike } from './AnyModelLike';

/** The widget module as anywidget ≥ 0.9 reads it (older versions read the named `render`). */
export default { render };
