// Proves that every Tab stop of the demo page and of lab.html outside the figure (whose viewports and panel
// figureAccess.spec.ts and panelA11y.spec.ts measure) shows a focus ring of at least 3:1, measured from the pixels of
// each stop focused and unfocused. It does not check the order of the stops.
import { focusRings } from './a11yAudit';
import { DEMO_URL, EMBED_URL, expect, test } from './support';

test("the demo page's own Tab stops show a focus ring of at least 3:1", async ({ page }) => {
  await page.goto(DEMO_URL);
  await expect(page.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const { stops, failures } = await focusRings(page, ':not([data-shading-viewports] *)', 80);
  expect(stops.length, stops.join(', ')).toBeGreaterThan(0);
  expect(failures, `of ${stops.join(', ')}`).toEqual([]);
});

test("lab.html's Tab stops show a focus ring of at least 3:1", async ({ page }) => {
  await page.goto(`${EMBED_URL}/dist/lab.html?config=/fixtures/submissions/grading.config.json&convention=course`);
  await page.waitForFunction(
    () => {
      const statuses = [...document.querySelectorAll('[data-lab-status]')].map((e) =>
        e.getAttribute('data-lab-status'),
      );
      return statuses.length > 0 && statuses.every((s) => s === 'ok' || s === 'error');
    },
    null,
    { timeout: 60_000 },
  );
  const { stops, failures } = await focusRings(page, '*', 150);
  expect(stops.length, stops.join(', ')).toBeGreaterThan(10);
  expect(failures, `of ${stops.join(', ')}`).toEqual([]);
});
