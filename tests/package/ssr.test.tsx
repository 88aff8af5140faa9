// Proves the built package imports in Node without a DOM (no window, no document touched), renders to a string on
// the server, carries 'use client', and that the element module defines nothing there. It does not run WebGL.
import { readFileSync } from 'node:fs';
import { createElement } from 'react';
import { renderToString } from 'react-dom/server';
import { describe, expect, it } from 'vitest';

const dist = new URL('../../packages/shading-viewports/dist/', import.meta.url);

describe('the package in Node', () => {
  it('has no DOM here, so any access to one would throw', () => {
    expect(typeof window).toBe('undefined');
    expect(typeof document).toBe('undefined');
  });

  it('imports and renders to a string without throwing; each viewport has its canvas, drawn on the client', async () => {
    const { ShadingViewports } = await import('shading-viewports');
    const html = renderToString(createElement(ShadingViewports, { mesh: 'sphere' }));
    expect(html).toContain('data-shading-viewports');
    expect(html).toContain('data-ready="false"');
    expect(html).toMatch(/data-shading="flat"[\s\S]*data-shading="gouraud"[\s\S]*data-shading="phong"/);
    // One plain canvas per viewport, focusable, an image named after its model and mesh from the first paint; the
    // shared WebGL renderer that fills them exists only in the browser.
    const canvases = html.match(/<canvas[^>]*tabindex="0"[^>]*role="img"[^>]*aria-label="[^"]*"/g) ?? [];
    expect(canvases.map((canvas) => /aria-label="(\w+) shading of the sphere\./.exec(canvas)?.[1])).toEqual([
      'Flat',
      'Gouraud',
      'Phong',
    ]);
  });

  it('marks the entry as a client component for React Server Components', () => {
    expect(readFileSync(new URL('index.js', dist), 'utf8')).toMatch(/^['"]use client['"];/);
  });

  it('importing the element module defines nothing and throws nothing', async () => {
    const element = await import('shading-viewports/element');
    expect(typeof element.defineShadingViewportsElement).toBe('function');
    expect(() => element.defineShadingViewportsElement()).not.toThrow();
    expect(typeof (globalThis as { customElements?: unknown }).customElements).toBe('undefined');
  });
});
