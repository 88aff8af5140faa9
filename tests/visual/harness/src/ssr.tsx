// A server-rendered React page (as Docusaurus and Next.js send) with <shading-viewports> in it, hydrated. The HTML is
// React's own renderToString of the tree, as the server would send it. `?define=after-hydration` (the default) defines
// the element as the recipes of docs/embedding.md do, from an effect, once React has hydrated the page;
// `?define=before-hydration` defines it first, as a <script> in the page's <head> would.
import { createElement, useEffect } from 'react';
import { hydrateRoot } from 'react-dom/client';
import { renderToString } from 'react-dom/server';

const define = new URLSearchParams(location.search).get('define') ?? 'after-hydration';
// What the recipes write inside the tag: what the figure shows, then the note for a page whose script did not load.
const DESCRIPTION = 'Flat, Gouraud and Phong shading of a gold teapot, side by side.';
const NOTE = 'If this note stays, the figure’s script did not load: check its path.';

function DefineShadingViewports() {
  useEffect(() => {
    void import('shading-viewports/element');
  }, []);
  return null;
}

function Lecture() {
  return (
    <article>
      <h1>Lecture 12: shading</h1>
      {createElement(
        'shading-viewports',
        { id: 'figure', mesh: 'teapot', light: '3,4,5', material: 'gold' },
        `${DESCRIPTION} `,
        <span data-fallback="">{NOTE}</span>,
      )}
      {define === 'after-hydration' && <DefineShadingViewports />}
    </article>
  );
}

const container = document.getElementById('root') as HTMLElement;
container.innerHTML = renderToString(<Lecture />);
if (define === 'before-hydration') await import('shading-viewports/element');
hydrateRoot(container, <Lecture />, {
  // What Docusaurus and Next.js do with a recoverable error: log it.
  onRecoverableError: (error) =>
    console.error(`recoverable React error: ${error instanceof Error ? error.message : String(error)}`),
});
