// Proves that axe-core finds no WCAG 2.1 A or AA violation (tags wcag2a, wcag2aa, wcag21a, wcag21aa) on the pages
// that show a figure: the demo, a course page of two figures and embed.html, each at 1280 and 320 CSS px, before
// `data-ready` (the mesh file held back) and after, with the panel open (beside the pictures) and in the narrow "rows"
// layout both folded and opened. lab.html is in a11yLab.spec.ts, the grading report in a11yReport.spec.ts. axe reads
// the DOM only: what the canvases show, focus rings and the keyboard path are checked in a11yKeyboard.spec.ts.
import type { Page } from '@playwright/test';
import { holdRequests, openPanel, panelHeight, violations, WIDTHS } from './a11yAudit';
import { DEMO_URL, EMBED_URL, expect, test } from './support';

/**
 * Opens a page of `count` figures whose meshes are /teapot.json at `width` px and audits it before ready, then after
 * (beside: the panel open; rows: folded, then opened as a user opens it).
 */
async function auditFigures(page: Page, url: string, count: number, width: number): Promise<string[]> {
  await page.setViewportSize({ width, height: 800 });
  const release = await holdRequests(page, '**/teapot.json');
  await page.goto(url);
  const roots = page.locator('[data-shading-viewports]');
  await expect(roots).toHaveCount(count);
  for (const root of await roots.all()) await expect(root).toHaveAttribute('data-ready', 'false');
  const found = await violations(page, `${width} px, before ready`);
  for (const root of await roots.all()) await expect(root).toHaveAttribute('data-ready', 'false');
  release();
  for (const root of await roots.all()) {
    // A figure draws once it is scrolled to (the second of two, at 320 px, starts below the window).
    await root.scrollIntoViewIfNeeded();
    await expect(root).toHaveAttribute('data-ready', 'true');
    await expect(root.locator('[data-shading-panel]')).toBeVisible();
  }
  const arrangement = width >= 764 ? 'beside' : 'rows';
  for (const root of await roots.all()) await expect(root).toHaveAttribute('data-arrangement', arrangement);
  if (arrangement === 'beside') {
    for (const root of await roots.all()) expect(await panelHeight(root)).toBeGreaterThan(200);
    found.push(...(await violations(page, `${width} px, ready, panel open`)));
  } else {
    for (const root of await roots.all()) expect(await panelHeight(root)).toBeLessThan(60);
    found.push(...(await violations(page, `${width} px, ready, rows, panel folded`)));
    for (const root of await roots.all()) await openPanel(root);
    found.push(...(await violations(page, `${width} px, ready, rows, panel opened`)));
  }
  return found;
}

const FIGURE_PAGES = [
  { name: 'the demo', url: DEMO_URL, count: 1 },
  { name: 'a course page of two figures', url: `${EMBED_URL}/two.html`, count: 2 },
  { name: 'embed.html', url: `${EMBED_URL}/dist/embed.html?mesh=/teapot.json&material=gold`, count: 1 },
];

for (const { name, url, count } of FIGURE_PAGES) {
  test(`axe finds no WCAG 2.1 AA violation on ${name}, before and after ready, panel open and folded, 1280 and 320 px`, async ({
    page,
  }) => {
    const found: string[] = [];
    for (const width of WIDTHS) found.push(...(await auditFigures(page, url, count, width)));
    expect(found, `${name}: axe's violations`).toEqual([]);
  });
}
