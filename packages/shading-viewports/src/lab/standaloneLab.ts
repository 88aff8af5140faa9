// dist/shading-lab.standalone.js: the shader lab with React, three, r3f, the component and CodeMirror inside, for a
// plain <script type="module"> and for dist/lab.html (marked by <html data-shading-lab-page>). Loading it defines
// <shading-lab>; the standalone figure bundle loads this file when its first <shading-lab> is put on a page.
import { attachLab } from './element/attachLab';
import { defineShadingLabElement } from './element/defineShadingLabElement';
import { startLabPage } from './page/startLabPage';

defineShadingLabElement(() => Promise.resolve({ attachLab }));
if (typeof document !== 'undefined' && document.documentElement.hasAttribute('data-shading-lab-page'))
  void startLabPage();

export { attachLab, defineShadingLabElement, startLabPage };
