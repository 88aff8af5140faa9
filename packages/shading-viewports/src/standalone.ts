// `shading-viewports/standalone`: the element with React, three, r3f and leva inside, for a plain
// <script type="module"> on a course page. Loading it defines <shading-viewports> (once, even if loaded twice), and
// on dist/embed.html (marked by its <html data-shading-viewports-embed>) builds the figure from the URL parameters.
import { defineShadingViewportsElement } from './element/defineShadingViewportsElement';
import { startEmbedPage } from './embed/startEmbedPage';
import { setDefaultEmbedPage } from './export/embedCode';
import { defineShadingLabElement } from './lab/element/defineShadingLabElement';

defineShadingViewportsElement();
// <shading-lab>: light here; the lab itself (with CodeMirror) is the file beside this one, fetched when a lab appears.
defineShadingLabElement(() => import(/* @vite-ignore */ new URL('./shading-lab.standalone.js', import.meta.url).href));
// The iframe of an embed code points at the embed.html beside this very file (dist/ ships them together).
setDefaultEmbedPage(import.meta.url.replace(/[?#].*$/, '').replace(/[^/]*$/, 'embed.html'));
if (typeof document !== 'undefined' && document.documentElement.hasAttribute('data-shading-viewports-embed'))
  startEmbedPage();

export * from './element';
export * from './index';
export { startEmbedPage };
