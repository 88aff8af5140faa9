// The component and the element on one page, both from the app's bundler with the app's own three (the recipe for a
// site that uses both). `?standalone=1` also loads the standalone bundle, which carries a three of its own.
import { createElement } from 'react';
import { createRoot } from 'react-dom/client';
import { ShadingViewports } from 'shading-viewports';
import 'shading-viewports/element';

if (new URLSearchParams(location.search).get('standalone') === '1') await import('shading-viewports/standalone');

createRoot(document.getElementById('root') as HTMLElement).render(
  <>
    <div id="component">
      <ShadingViewports mesh="teapot" material="silver" controls={false} />
    </div>
    {createElement('shading-viewports', { id: 'element', mesh: 'teapot', material: 'gold', controls: 'false' })}
  </>,
);
