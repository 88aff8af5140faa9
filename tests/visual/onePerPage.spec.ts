// Proves that a course page with two figures and a lab (tests/embed/pages/one-copy.html: the figure bundle and the
// lab bundle, each by its own script tag) runs one copy of the package: by the network log, one file holds three.js
// and one holds React (each found by a string only its own code has), the lab's file is its own code and CodeMirror
// importing the rest from the figure bundle, and the page makes one WebGL context for the three viewports and the
// lab's pictures (one shared renderer: it keeps one context per antialias setting, so the figures are drawn without
// antialiasing, as the lab draws; two copies made two contexts here). It prints the bytes the page loads. It does not
// measure load time.
import { gzipSync } from 'node:zlib';
import { EMBED_URL, expect, test } from './support';

// In three's own code only: it registers itself on window under this name.
const THREE_MARK = '__THREE__';
// React's element symbol, in React's own code (react and react-dom of one copy sit in one file here).
const REACT_MARK = 'react.transitional.element';

test('two figures and a lab: one three.js, one React, one WebGL context', async ({ page }) => {
  test.setTimeout(150_000);
  await page.addInitScript(() => {
    // Every WebGL context the page makes, on a canvas element or an OffscreenCanvas, with what it was asked for:
    // three's WebGLRenderer asks for a powerPreference, the package's one-pixel probes do not.
    const made: { gl: WebGLRenderingContext; renderer: boolean }[] = [];
    (window as unknown as { webglContexts: typeof made }).webglContexts = made;
    for (const kind of [HTMLCanvasElement, OffscreenCanvas]) {
      const getContext = kind.prototype.getContext as (...a: unknown[]) => unknown;
      (kind.prototype as { getContext: unknown }).getContext = function (this: unknown, ...args: unknown[]) {
        const context = getContext.apply(this, args);
        if (context && /^(webgl2?|experimental-webgl)$/.test(String(args[0])))
          made.push({
            gl: context as WebGLRenderingContext,
            renderer: typeof (args[1] as { powerPreference?: string } | undefined)?.powerPreference === 'string',
          });
        return context;
      };
    }
  });
  const scripts: { url: string; body: Buffer }[] = [];
  page.on('response', async (response) => {
    if (!/javascript/.test(response.headers()['content-type'] ?? '')) return;
    scripts.push({ url: new URL(response.url()).pathname, body: await response.body() });
  });
  await page.goto(`${EMBED_URL}/one-copy.html`);
  for (const id of ['first', 'second'])
    await expect(page.locator(`#${id} [data-shading-viewports]`)).toHaveAttribute('data-ready', 'true', {
      timeout: 90_000,
    });
  await page.waitForFunction(
    () => (window as unknown as { labEvents: Array<{ type: string }> }).labEvents.some((e) => e.type === 'verdict'),
    null,
    { timeout: 90_000 },
  );

  const files = scripts.map((s) => s.url).sort();
  const bytes = scripts.reduce((sum, s) => sum + s.body.length, 0);
  const gzip = scripts.reduce((sum, s) => sum + gzipSync(s.body).length, 0);
  console.log(`${files.join(', ')}: ${(bytes / 1024).toFixed(0)} kB, ${(gzip / 1024).toFixed(0)} kB gzip`);
  // Each file fetched once, and three and React in one of them.
  expect(new Set(files).size).toBe(files.length);
  const holding = (mark: string) => scripts.filter((s) => s.body.includes(mark)).map((s) => s.url);
  expect(holding(THREE_MARK)).toEqual(['/dist/shading-viewports.standalone.js']);
  expect(holding(REACT_MARK)).toEqual(['/dist/shading-viewports.standalone.js']);
  // The lab's file is the lab: CodeMirror, and the rest from the figure bundle's module.
  const lab = scripts.find((s) => s.url === '/dist/shading-lab.standalone.js');
  expect(lab, files.join(', ')).toBeDefined();
  expect(lab!.body.toString()).toContain('from"./shading-viewports.standalone.js"');
  // Both elements of one package: the lab's pictures and the figures' viewports drawn by one shared renderer.
  const contexts = await page.evaluate(() =>
    (window as unknown as { webglContexts: { gl: WebGLRenderingContext; renderer: boolean }[] }).webglContexts.map(
      (c) => ({ renderer: c.renderer, live: !c.gl.isContextLost() }),
    ),
  );
  console.log('WebGL contexts made:', JSON.stringify(contexts));
  expect(contexts.filter((c) => c.renderer)).toEqual([{ renderer: true, live: true }]);
  await expect(page.locator('#lab [data-lab-model="phong"]')).toBeVisible();
});
