// Proves the lab (dist/lab.html) for WCAG 2.1 AA by axe: no violation of tags wcag2a, wcag2aa, wcag21a and wcag21aa at
// 1280 and 320 CSS px, before its first verdicts (the course config held back) and after. It does not take the lab's
// keyboard path, nor check what its pictures show.
import type { Page } from '@playwright/test';
import { holdRequests, violations, WIDTHS } from './a11yAudit';
import { EMBED_URL, expect, test } from './support';

/** Every model of the lab shows a verdict or an error for its current text. */
const settled = (page: Page) =>
  page.evaluate(() => {
    const statuses = [...document.querySelectorAll('[data-lab-status]')].map((e) => e.getAttribute('data-lab-status'));
    return statuses.length > 0 && statuses.every((s) => s === 'ok' || s === 'error' || s === 'unavailable');
  });

test('axe finds no WCAG 2.1 AA violation on lab.html, before and after its verdicts, 1280 and 320 px', async ({
  page,
}) => {
  const found: string[] = [];
  for (const width of WIDTHS) {
    await page.setViewportSize({ width, height: 800 });
    // The course's config, held back: the lab stays before its first verdicts for as long as the audit takes.
    const release = await holdRequests(page, '**/grading.config.json');
    await page.goto(`${EMBED_URL}/dist/lab.html?config=/fixtures/submissions/grading.config.json&convention=course`);
    await page.locator('body *').first().waitFor();
    expect(await settled(page)).toBe(false);
    found.push(...(await violations(page, `${width} px, before the verdicts`)));
    expect(await settled(page)).toBe(false);
    release();
    await expect.poll(() => settled(page), { timeout: 60_000 }).toBe(true);
    found.push(...(await violations(page, `${width} px, with its verdicts`)));
  }
  expect(found, "lab.html: axe's violations").toEqual([]);
});
