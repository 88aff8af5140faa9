// Proves what the recipes of docs/embedding.md rely on beyond the plain page (embed.spec.ts) and the iframe
// (iframe.spec.ts): a figure on a slide that reveal.js scales with a CSS transform keeps the slide's layout (its
// arrangement and canvases follow the slide's own size, not the scaled one); text given to the element's properties,
// as React 19 does with the attributes of JSX or MDX (Docusaurus), reads as the attributes would. It does not run reveal.js, MkDocs,
// Docusaurus, Quarto or Jupyter Book (the Next.js recipe has its own test: npm run test:nextjs).
import { EMBED_URL, expect, expectShaded, pixelsOf, test } from './support';

test('on a slide scaled by a transform, the figure lays out at the slide’s size and its canvases fill their cells', async ({
  page,
}) => {
  await page.goto(`${EMBED_URL}/slides.html`);
  const root = page.locator('#figure [data-shading-viewports]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  // 1100 px of slide: side by side, although only 660 px show on screen.
  await expect(root).toHaveAttribute('data-arrangement', 'beside');
  const cells = await page.locator('#figure [data-shading]').evaluateAll((elements) =>
    (elements as HTMLElement[]).map((cell) => {
      const canvas = cell.querySelector('canvas')!;
      return {
        cell: [cell.offsetWidth, cell.offsetHeight],
        canvas: [canvas.offsetWidth, canvas.offsetHeight],
        pixels: canvas.width,
      };
    }),
  );
  for (const { cell, canvas, pixels } of cells) {
    expect(canvas).toEqual(cell);
    expect(pixels).toBe(cell[0]);
  }
  expectShaded(await pixelsOf(page.locator('#figure [data-shading="phong"] canvas')), 'phong');
});

test('text set as a property reads as its attribute: JSX and MDX in React 19 set custom-element props as properties', async ({
  page,
}) => {
  await page.goto(`${EMBED_URL}/element.html`);
  const figure = page.locator('#figure');
  await expect(figure.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  await figure.evaluate((element) => {
    const props = element as unknown as Record<string, unknown>;
    props.light = '-4,1,3';
    props.models = 'gouraud,phong';
    props.zoom = '1.5';
  });
  await expect(figure.locator('[data-shading]')).toHaveCount(2);
  await expect(figure.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  await expect(figure.getByLabel('light x', { exact: true })).toHaveValue('-4.0');
  await expect(figure.getByLabel('zoom', { exact: true })).toHaveValue('1.50');
  await expect(figure.locator('[role="alert"]')).toHaveCount(0);
});
