// Proves what a course site needs beyond one plain page: the recipes' text inside the tag (what the figure shows, and a
// `data-fallback` note) shows while the figure's script is missing, goes once it runs, and its sentence, never the
// note, is then the figure's description; a server-rendered React page (Docusaurus, Next.js) that defines the element after
// hydrating, as the recipes do, logs no recoverable error (and one that defines it first does: the check can fail);
// the component and the element from one bundler share one three.js (no "Multiple instances" warning, which the
// standalone bundle beside them does give). It does not run any site generator (npm run test:platforms does).
import { EMBED_URL, HARNESS_URL, expect, expectShaded, pixelsOf, test } from './support';

// As fallback.html (and every recipe of docs/embedding.md) writes them inside the tag.
const DESCRIPTION = 'Flat, Gouraud and Phong shading of a gold teapot, side by side.';
const NOTE = 'If this note stays, the figure’s script did not load: check its path.';

test('the tag text and its fallback note stay when the script is missing', async ({ page, allowConsoleErrors }) => {
  allowConsoleErrors(/404|Failed to load|Failed to fetch/);
  await page.goto(`${EMBED_URL}/fallback.html?missing`);
  await page.waitForEvent('console', (message) => message.text().includes('did not load'));
  await expect(page.locator('#figure')).toHaveText(`${DESCRIPTION} ${NOTE}`);
  await expect(page.locator('#figure [data-fallback]')).toHaveText(NOTE);
  await expect(page.locator('#figure [data-fallback]')).toBeVisible();
  expect(await page.evaluate(() => customElements.get('shading-viewports'))).toBeUndefined();
});

test('the tag text goes when the figure shows, its sentence the description without the note, and comes back when the figure is removed', async ({
  page,
}) => {
  await page.goto(`${EMBED_URL}/fallback.html`);
  const figure = page.locator('#figure');
  await expect(figure.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  await expect(figure).not.toContainText('If this note stays');
  await expect(figure.getByRole('figure')).toHaveAccessibleDescription(DESCRIPTION);
  expectShaded(await pixelsOf(figure.locator('[data-shading="phong"] canvas')), 'phong');
  const text = await figure.evaluate(async (element) => {
    const parent = element.parentElement!;
    element.remove();
    await new Promise((resolve) => setTimeout(resolve, 50));
    const after = [element.textContent, element.querySelector('[data-fallback]')?.textContent];
    parent.appendChild(element);
    return after;
  });
  expect(text).toEqual([`${DESCRIPTION} ${NOTE}`, NOTE]);
  await expect(figure.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  await expect(figure).not.toContainText('If this note stays');
  await expect(figure.getByRole('figure')).toHaveAccessibleDescription(DESCRIPTION);
});

test('a server-rendered React page that defines the element after hydrating logs no recoverable error', async ({
  page,
}) => {
  await page.goto(`${HARNESS_URL}/ssr.html`);
  const figure = page.locator('#figure');
  await expect(figure.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  await expect(figure).not.toContainText('If this note stays');
  // React 19 rendered the tag's text and its note; the element reads the sentence only.
  await expect(figure.getByRole('figure')).toHaveAccessibleDescription(DESCRIPTION);
  expectShaded(await pixelsOf(figure.locator('[data-shading="gouraud"] canvas')), 'gouraud');
  // The auto fixture fails the test on the console.error that onRecoverableError writes.
});

test('control: the element defined before hydration gives React a recoverable hydration error (#418)', async ({
  page,
  allowConsoleErrors,
}) => {
  allowConsoleErrors(/recoverable React error/);
  const recoverable = page.waitForEvent('console', (message) => message.text().startsWith('recoverable React error'));
  await page.goto(`${HARNESS_URL}/ssr.html?define=before-hydration`);
  expect((await recoverable).text()).toMatch(/#418|[Hh]ydrat/);
});

for (const standalone of [false, true]) {
  test(`the component and the element from the bundler: ${standalone ? 'with the standalone bundle too, three warns of two copies' : 'one three.js, no warning'}`, async ({
    page,
  }) => {
    const warnings: string[] = [];
    page.on('console', (message) => {
      if (message.text().includes('Multiple instances of Three.js')) warnings.push(message.text());
    });
    await page.goto(`${HARNESS_URL}/both.html${standalone ? '?standalone=1' : ''}`);
    for (const id of ['#component', '#element'])
      await expect(page.locator(`${id} [data-shading-viewports]`)).toHaveAttribute('data-ready', 'true');
    expectShaded(await pixelsOf(page.locator('#element [data-shading="phong"] canvas')), 'phong');
    expect(warnings.length > 0).toBe(standalone);
  });
}
