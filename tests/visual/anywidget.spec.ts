// Proves dist/anywidget.js keeps anywidget's front-end contract with a minimal model stand-in (get, on, off): render
// shows the figure from the traits, a trait change (text, or a course-JSON object for the mesh) updates it, and the
// function it returns removes the figure and every listener. It does not run Jupyter, the kernel or anywidget itself.
import { EMBED_URL, expect, expectShaded, pixelsOf, test } from './support';

test('render({ model, el }) draws the traits, follows their changes and cleans up', async ({ page }) => {
  await page.goto(`${EMBED_URL}/anywidget.html`);
  const root = page.locator('#output shading-viewports [data-shading-viewports]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  await expect(page.locator('#output [data-shading]')).toHaveCount(3);
  await expect(page.getByLabel('light x', { exact: true })).toHaveValue('3.0');
  expectShaded(await pixelsOf(page.locator('#output [data-shading="phong"] canvas')), 'phong');

  await page.evaluate(() => window.widget.set('models', 'gouraud,phong'));
  await expect(page.locator('#output [data-shading]')).toHaveCount(2);
  await page.evaluate(() => window.widget.set('light', '-4,1,3'));
  await expect(page.getByLabel('light x', { exact: true })).toHaveValue('-4.0');
  // The mesh as a course-JSON object, as a Python dict trait arrives.
  await page.evaluate(async () => window.widget.set('mesh', await (await fetch('/teapot.json')).json()));
  await expect(root).toHaveAttribute('data-ready', 'true');
  expectShaded(await pixelsOf(page.locator('#output [data-shading="gouraud"] canvas')), 'gouraud');
  // None (null) gives the default back: all three models.
  await page.evaluate(() => window.widget.set('models', null));
  await expect(page.locator('#output [data-shading]')).toHaveCount(3);

  expect(await page.evaluate(() => window.widget.listenerCount())).toBeGreaterThan(0);
  await page.evaluate(() => window.widget.cleanup());
  await expect(page.locator('#output *')).toHaveCount(0);
  expect(await page.evaluate(() => window.widget.listenerCount())).toBe(0);
});

declare global {
  interface Window {
    widget: { cleanup(): void; set(name: string, value: unknown): void; listenerCount(): number };
  }
}
